#!/usr/bin/env python3
"""Random layouts solved from Python: robots crossing a square past random obstacles.

    python3 examples/random_layouts.py [--count 4] [--robots 2] [--seed 1] [--out random_layouts.png]

Each layout is built as a dict in the problem file's form (docs/problem-format.md) in a loop: robots
start on a circle and swap to the opposite point, obstacles are drawn at random inside it. A layout
the loader refuses (e.g. an obstacle over a start) is redrawn, and the reason printed: it is the
ProblemError naming the key path. Every layout is solved by the direct method (search + IPOPT
refinement, verified), and the paths are drawn side by side into one figure.
Needs the module (scripts/run.sh or scripts/test.sh install it), numpy and matplotlib.
"""
import argparse
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ocp_group  # noqa: E402


def random_layout(rng, robots, radius=5.0):
    """A problem dict: `robots` differential-drive robots swapping across a circle, 1-3 obstacles."""
    phase = rng.uniform(0, 2 * math.pi)
    group = []
    for j in range(robots):
        a = phase + 2 * math.pi * j / robots
        start = np.array([radius * math.cos(a), radius * math.sin(a)]) + radius
        target = 2 * radius - start
        heading = math.atan2(*(target - start)[::-1])
        group.append({"name": f"r{j + 1}", "model": "differential_drive",
                      "initial": [*start.round(3), round(heading, 3)], "target": [*target.round(3), round(heading, 3)],
                      "control_lower": [-10, -10], "control_upper": [10, 10]})
    obstacles = [{"center": rng.uniform(0.25 * radius, 1.75 * radius, 2).round(3), "radius": round(rng.uniform(0.6, 1.5), 3)}
                 for _ in range(rng.integers(1, 4))]
    return {"robots": group, "obstacles": obstacles, "min_distance": 1.5, "epsilon": 0.01, "epsilon0": 0.1,
            "weights": {"a": 2, "b": 2, "c": 1}, "objective": "time"}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=4, help="layouts (default 4)")
    parser.add_argument("--robots", type=int, default=2, help="robots per layout (default 2)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the layouts and the solves")
    parser.add_argument("--threads", type=int, default=0, help="worker threads (0: all)")
    parser.add_argument("--out", default="random_layouts.png", help="figure (default random_layouts.png)")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    solved = []
    while len(solved) < args.count:
        layout = random_layout(rng, args.robots)
        try:
            problem = ocp_group.load_problem(layout)
        except ocp_group.ProblemError as e:  # a random draw the loader refuses: draw again
            print(f"layout refused, redrawn: {e}")
            continue
        result = ocp_group.solve(problem, method="direct", seed=args.seed, threads=args.threads)
        print(f"layout {len(solved) + 1}: {result.status}, J = {result.J:.4f}, t_f = {result.t_f:.4f}, "
              f"closest approach {result.summary['verified']['min_robot_distance']:.3f}, "
              f"{result.wall_seconds:.1f} s")
        solved.append((layout, result))

    columns = min(args.count, 4)
    rows = math.ceil(args.count / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 3.2 * rows), squeeze=False)
    for ax in axes.flat[len(solved):]:
        ax.axis("off")
    for ax, (layout, result) in zip(axes.flat, solved):
        for o in layout["obstacles"]:
            ax.add_patch(plt.Circle(o["center"], o["radius"], color="tab:red", alpha=0.35, lw=0))
        states = result.states  # columns t, r1_x, r1_y, r1_theta, ...
        for robot in layout["robots"]:
            name = robot["name"]
            line, = ax.plot(states[f"{name}_x"], states[f"{name}_y"], lw=1.8)
            ax.plot(*robot["target"][:2], "*", color=line.get_color(), ms=10, mec="k")
        ax.set_xlim(-1, 11)
        ax.set_ylim(-1, 11)
        ax.set_aspect("equal")
        ax.set_title(f"{result.status}\nJ = {result.J:.3f}, t_f = {result.t_f:.3f}", fontsize=9)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"figure: {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
