#!/usr/bin/env python3
"""Figures of an ocp_group run directory, like the paper's Figures 1-10.

    python3 apps/ocp_group_plot.py RUN_DIR [--out DIR]

Reads RUN_DIR/summary.yaml and RUN_DIR/trajectory.csv and writes into DIR (default RUN_DIR):
  trajectories.png   paths with obstacles to scale, start (circle) and target (star) marked, and
                     robot footprints (circles of diameter d) at a few instants
  controls.png       every control over time, one panel each
  control_<robot>_<u>.png  one control per file (the paper's Figures 2-5 and 7-10)
  switching.png      for a PMP extremal (columns <robot>_sigma_<u>): each control with its bounds beside
                     its switching function sigma = dH/du, the bang and singular arcs side by side
  hamiltonian.png    for a PMP extremal (column H_eps): H_eps(t), constant (0) along the extremal
Needs matplotlib and PyYAML (Debian: python3-matplotlib, python3-yaml; scripts/setup.sh installs them).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402


def read_run(run_dir):
    with open(os.path.join(run_dir, "summary.yaml")) as f:
        summary = yaml.safe_load(f)
    with open(os.path.join(run_dir, "trajectory.csv")) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(v) for v in r] for r in rows[1:]]
    columns = {name: [r[i] for r in data] for i, name in enumerate(header)}
    return summary, columns


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)  # whole or not at all


def plot_trajectories(summary, cols, out_dir):
    settings = summary["settings"]
    d = float(settings["min_distance"])
    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    for o in settings["obstacles"]:
        ax.add_patch(plt.Circle(o["center"], o["radius"], color="tab:red", alpha=0.35, lw=0))
        ax.add_patch(plt.Circle(o["center"], o["radius"], color="tab:red", fill=False, lw=1.5))
    t = cols["t"]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    instants = [int(k * (len(t) - 1) / 4) for k in range(5)] if t else []
    for j, robot in enumerate(settings["robots"]):
        name, c = robot["name"], colours[j % len(colours)]
        x, y = cols[f"{name}_x"], cols[f"{name}_y"]
        ax.plot(x, y, color=c, lw=2, label=name)
        ax.plot(*robot["initial"][:2], "o", color=c, ms=8)
        ax.plot(*robot["target"][:2], "*", color=c, ms=14, mec="k")
        if d > 0:
            for i in instants:
                ax.add_patch(plt.Circle((x[i], y[i]), d / 2, color=c, fill=False, ls="--", lw=1, alpha=0.8))
                ax.annotate(f"{t[i]:.2f}s", (x[i], y[i]), fontsize=7, color=c, xytext=(3, 3), textcoords="offset points")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    verified = summary.get("verified", {})
    ax.set_title(f"{summary['method']}: J = {summary['J']:.4f}, t_f = {summary['t_f']:.4f}\n"
                 f"verified clearance {verified.get('min_obstacle_clearance', float('nan')):.3f}, "
                 f"min robot distance {verified.get('min_robot_distance', float('nan')):.3f}")
    ax.legend(loc="best")
    save(fig, os.path.join(out_dir, "trajectories.png"))


def control_names(summary, cols):
    names = []
    for robot in summary["settings"]["robots"]:
        prefix = robot["name"] + "_"
        for key in cols:
            if key.startswith(prefix) and key[len(prefix):] in ("u1", "u2", "v", "omega", "ax", "ay"):
                names.append(key)
    return names


def plot_controls(summary, cols, out_dir):
    names = control_names(summary, cols)
    t = cols["t"]
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 1.9 * len(names)), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        ax.step(t, cols[name], where="post", lw=1.2)
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    save(fig, os.path.join(out_dir, "controls.png"))
    for name in names:
        fig, ax = plt.subplots(figsize=(6, 2.6))
        ax.step(t, cols[name], where="post", lw=1.2)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(name)
        ax.set_title(f"{summary['method']} control {name}")
        ax.grid(alpha=0.3)
        save(fig, os.path.join(out_dir, f"control_{name}.png"))


def plot_switching(summary, cols, out_dir):
    names = [n for n in control_names(summary, cols) if n.replace("_", "_sigma_", 1) in cols]
    if not names:
        return
    bounds = {}
    for robot in summary["settings"]["robots"]:
        for i, key in enumerate(k for k in cols if k.startswith(robot["name"] + "_") and k in names):
            bounds[key] = (robot["control_lower"][i], robot["control_upper"][i])
    t = cols["t"]
    fig, axes = plt.subplots(len(names), 2, figsize=(11, 1.9 * len(names)), sharex=True, squeeze=False)
    for row, name in enumerate(names):
        ax_u, ax_s = axes[row]
        ax_u.plot(t, cols[name], lw=1.2)
        for b in bounds.get(name, ()):
            ax_u.axhline(b, color="k", lw=0.8, ls=":")
        ax_u.set_ylabel(name)
        sigma = name.replace("_", "_sigma_", 1)
        ax_s.plot(t, cols[sigma], lw=1.2, color="tab:orange")
        ax_s.axhline(0.0, color="k", lw=0.8)
        ax_s.set_ylabel(sigma)
        for ax in (ax_u, ax_s):
            ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    axes[-1, 1].set_xlabel("t [s]")
    fig.suptitle("controls (bounds dotted) and switching functions: bang where sigma is away from 0")
    save(fig, os.path.join(out_dir, "switching.png"))
    if "H_eps" in cols:
        fig, ax = plt.subplots(figsize=(7, 2.6))
        ax.plot(t, cols["H_eps"], lw=1.2)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("H_eps")
        ext = summary.get("extremal", {})
        ax.set_title(f"smoothed Hamiltonian along the extremal: drift {ext.get('hamiltonian_drift', float('nan')):.2e}")
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(alpha=0.3)
        save(fig, os.path.join(out_dir, "hamiltonian.png"))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--out", default=None, help="output directory (default: the run directory)")
    args = parser.parse_args(argv)
    out_dir = args.out or args.run_dir
    try:
        summary, cols = read_run(args.run_dir)
    except (OSError, KeyError, ValueError, yaml.YAMLError) as e:
        print(f"ocp_group_plot: cannot read run directory {args.run_dir}: {e}", file=sys.stderr)
        return 1
    os.makedirs(out_dir, exist_ok=True)
    plot_trajectories(summary, cols, out_dir)
    plot_controls(summary, cols, out_dir)
    plot_switching(summary, cols, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
