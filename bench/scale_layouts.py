#!/usr/bin/env python3
"""Layouts of growing groups for the scaling benchmark (bench/run_scale.sh).

scale_layouts.py DIR writes problem-only files (defaults for everything else, as a user would write them):
  circle_MM.yaml  M robots evenly on a circle, each going to the antipodal point past two obstacles
                  in the centre (the circle grows with M so that neighbours start 2.5 d apart);
  rows_MM.yaml    two facing rows of M/2 robots swapping sides through a regular obstacle field;
  field_MM_S.yaml M robots crossing an irregular field of obstacles (radius 0.6-1.5) between random
                  points on opposite sides, seed S: no fixed rule (keep left, keep right) is right.
All robots are differential drives with u in [-10, 10]^2, d = 2 (1.5 in the fields), the paper's
weights.
"""
import math
import os
import random
import sys

HEADER = "# {}\n"
FOOTER = ["epsilon: 0.01", "epsilon0: 0.1", "weights: {a: 2, b: 2, c: 1}", "objective: time"]


def robot_lines(i, p, q, a=0.0, b=0.0):
    return [f"  - name: r{i + 1}", "    model: differential_drive",
            f"    initial: [{p[0]:.4f}, {p[1]:.4f}, {a:.4f}]", f"    target: [{q[0]:.4f}, {q[1]:.4f}, {b:.4f}]",
            "    control_lower: [-10, -10]", "    control_upper: [10, 10]"]


def document(comment, robots, obstacles, d):
    out = [HEADER.format(comment).rstrip(), "robots:"]
    for i, r in enumerate(robots):
        out += robot_lines(i, *r)
    if obstacles:
        out.append("obstacles:")
        out += [f"  - {{center: [{c[0]:.4f}, {c[1]:.4f}], radius: {r:.4f}}}" for c, r in obstacles]
    out.append(f"min_distance: {d}")
    return "\n".join(out + FOOTER) + "\n"


def circle(M, d=2.0):
    R = max(8.0, 2.5 * d * M / (2 * math.pi))
    robots = []
    for j in range(M):
        a = 2 * math.pi * j / M
        p = (R * math.cos(a), R * math.sin(a))
        robots.append((p, (-p[0], -p[1])))
    s = R / 8.0
    obstacles = [((0.0, 3.0 * s), 2.0), ((0.0, -3.0 * s), 2.0)]
    return document(f"{M} robots on a circle of radius {R:.2f}, each to the antipodal point past two obstacles",
                    robots, obstacles, d)


def rows(M, d=2.0):
    half = M // 2
    gap = 2.5 * d
    width = gap * (half - 1)
    depth = max(10.0, 0.6 * width + 8.0)
    robots = []
    for j in range(half):
        x = -width / 2 + gap * j
        robots.append(((x, 0.0), (x, depth)))
        robots.append(((x + 0.5 * gap if half > 1 else x + 1.0, depth), (x + 0.5 * gap if half > 1 else x + 1.0, 0.0)))
    obstacles = []
    cols = max(1, half - 1)
    for i in range(cols):
        x = -width / 2 + gap * (i + 0.75) if half > 1 else 0.5
        y = depth * (0.4 if i % 2 == 0 else 0.6)
        obstacles.append(((x, y), 1.0))
    return document(f"two facing rows of {half} robots swapping sides through {len(obstacles)} obstacles",
                    robots[:M], obstacles, d)


def field(M, seed, d=1.5):
    rnd = random.Random(1000 * M + seed)
    size = max(10.0, 3.2 * d * math.sqrt(M) * 1.6)
    n_obs = max(3, int(round(1.2 * math.sqrt(M) + 3)))
    obstacles = []
    tries = 0
    while len(obstacles) < n_obs and tries < 10000:
        tries += 1
        c = (rnd.uniform(0.25 * size, 0.75 * size), rnd.uniform(0.2 * size, 0.8 * size))
        r = rnd.uniform(0.6, 1.5)
        if all(math.hypot(c[0] - o[0][0], c[1] - o[0][1]) > r + o[1] + d + 0.5 for o in obstacles):
            obstacles.append((c, r))
    robots, points = [], []
    tries = 0
    while len(robots) < M and tries < 100000:
        tries += 1
        p = (rnd.uniform(0.0, 0.12 * size), rnd.uniform(0.0, size))
        q = (rnd.uniform(0.88 * size, size), rnd.uniform(0.0, size))
        if rnd.random() < 0.5:
            p, q = q, p
        if any(math.hypot(p[0] - s[0], p[1] - s[1]) < d + 0.6 or math.hypot(q[0] - s[0], q[1] - s[1]) < d + 0.6
               for s in points):
            continue
        points += [p, q]
        robots.append((p, q, rnd.uniform(-math.pi, math.pi), rnd.uniform(-math.pi, math.pi)))
    return document(f"{M} robots crossing an irregular field of {len(obstacles)} obstacles (seed {seed})",
                    robots, obstacles, d)


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    files = {}
    for M in (2, 4, 8, 16, 32):
        files[f"circle_{M:02d}.yaml"] = circle(M)
    for M in (4, 8, 16, 32):
        files[f"rows_{M:02d}.yaml"] = rows(M)
    for M in (2, 4, 8, 16, 32):
        for seed in (1, 2):
            files[f"field_{M:02d}_{seed}.yaml"] = field(M, seed)
    for name, text in files.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)
    print(f"{len(files)} layouts in {out}")


if __name__ == "__main__":
    main()
