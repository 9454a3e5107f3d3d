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
With --animate, also
  motion.gif         the motion: robots as discs of radius d/2 with their heading, obstacles, trails,
                     the time, and the closest approach of two robots marked (in red at its instant);
                     frames = clamp(ceil(FPS * t_f) + 1, 2, MAX_FRAMES) at FPS frames per second of
                     the motion's own time (default FPS = 20, MAX_FRAMES = 60; a longer motion is shown
                     faster), 4.5 x 4.5 inches at 80 dpi (360 x 360 pixels), so that the paper's problem stays well below 2 MB
  motion.mp4         the same, when ffmpeg is on PATH
Needs matplotlib and PyYAML (Debian: python3-matplotlib, python3-yaml; scripts/setup.sh installs them).
"""
import argparse
import csv
import math
import os
import shutil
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


def num(value, default=float("nan")):
    """A number of summary.yaml: PyYAML reads some (1e-06, .inf written otherwise) as strings."""
    try:
        return float(value)
    except (TypeError, ValueError):
        return default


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
    ax.set_title(f"{summary['method']}: J = {num(summary['J']):.4f}, t_f = {num(summary['t_f']):.4f}\n"
                 f"verified clearance {num(verified.get('min_obstacle_clearance')):.3f}, "
                 f"min robot distance {num(verified.get('min_robot_distance')):.3f}")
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


def frame_count(t_f, fps=20, max_frames=60):
    """Frames of motion.gif: one every 1/fps seconds of the motion and the last instant, at most max_frames."""
    if not math.isfinite(t_f) or t_f <= 0:
        return 2
    return max(2, min(max_frames, math.ceil(fps * t_f) + 1))


def closest_approach(settings, cols):
    """(row, j, k, distance) of the closest approach of two robots' centres, or None for one robot."""
    robots = [r["name"] for r in settings["robots"]]
    best = None
    for j in range(len(robots)):
        for k in range(j + 1, len(robots)):
            xj, yj = cols[f"{robots[j]}_x"], cols[f"{robots[j]}_y"]
            xk, yk = cols[f"{robots[k]}_x"], cols[f"{robots[k]}_y"]
            for i in range(len(xj)):
                d = math.hypot(xj[i] - xk[i], yj[i] - yk[i])
                if best is None or d < best[3]:
                    best = (i, j, k, d)
    return best


def animate(summary, cols, out_dir, fps=20, max_frames=60):
    """Writes motion.gif (and motion.mp4 with ffmpeg); returns the number of frames."""
    from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter

    settings = summary["settings"]
    d = num(settings.get("min_distance"), 0.0)
    t = cols["t"]
    t_f = t[-1] if t else 0.0
    frames = frame_count(t_f, fps, max_frames)
    # The row shown at each frame: the last row at or before the frame's time (the last frame: the end).
    times = [t_f * f / (frames - 1) for f in range(frames)]
    rows, i = [], 0
    for tau in times:
        while i + 1 < len(t) and t[i + 1] <= tau + 1e-12:
            i += 1
        rows.append(i)
    rows[-1] = len(t) - 1
    robots = settings["robots"]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, ax = plt.subplots(figsize=(4.5, 4.5), dpi=80)
    xs = [v for r in robots for v in cols[f"{r['name']}_x"]] + [o["center"][0] for o in settings["obstacles"]]
    ys = [v for r in robots for v in cols[f"{r['name']}_y"]] + [o["center"][1] for o in settings["obstacles"]]
    pad = max([d] + [o["radius"] for o in settings["obstacles"]]) + 0.3
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(min(ys) - pad, max(ys) + pad)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    for o in settings["obstacles"]:
        ax.add_patch(plt.Circle(o["center"], o["radius"], color="tab:red", alpha=0.35, lw=0))
    closest = closest_approach(settings, cols)
    if closest:
        row, j, k, dist = closest
        pj = (cols[f"{robots[j]['name']}_x"][row], cols[f"{robots[j]['name']}_y"][row])
        pk = (cols[f"{robots[k]['name']}_x"][row], cols[f"{robots[k]['name']}_y"][row])
        ax.plot([pj[0], pk[0]], [pj[1], pk[1]], color="red", lw=1.5, ls=":", marker="x", ms=6)
        ax.set_title(f"closest approach {dist:.3f} (d = {d:g}) at t = {t[row]:.3f}", fontsize=9)
    trails, discs, headings = [], [], []
    for j, r in enumerate(robots):
        c = colours[j % len(colours)]
        ax.plot(*r["target"][:2], "*", color=c, ms=10, mec="k")
        trails.append(ax.plot([], [], color=c, lw=1.5)[0])
        discs.append(ax.add_patch(plt.Circle((0, 0), max(d / 2, 0.05), color=c, alpha=0.6)))
        headings.append(ax.plot([], [], color="k", lw=1.5)[0])
    stamp = ax.text(0.02, 0.96, "", transform=ax.transAxes, fontsize=9, va="top")

    def draw(f):
        i = rows[f]
        at_closest = closest is not None and rows[f] == min(rows, key=lambda r: abs(r - closest[0]))
        for j, r in enumerate(robots):
            name = r["name"]
            x, y = cols[f"{name}_x"], cols[f"{name}_y"]
            trails[j].set_data(x[: i + 1], y[: i + 1])
            discs[j].center = (x[i], y[i])
            near = at_closest and j in (closest[1], closest[2])
            discs[j].set_edgecolor("red" if near else "none")
            discs[j].set_linewidth(2.5 if near else 0)
            theta = cols.get(f"{name}_theta")
            if theta is not None:
                length = max(d / 2, 0.05)
                headings[j].set_data([x[i], x[i] + length * math.cos(theta[i])],
                                     [y[i], y[i] + length * math.sin(theta[i])])
        stamp.set_text(f"t = {t[i]:.3f} s")
        return trails + discs + headings + [stamp]

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    path = os.path.join(out_dir, "motion.gif")
    tmp = os.path.join(out_dir, ".motion.tmp.gif")
    anim.save(tmp, writer=PillowWriter(fps=fps))
    os.replace(tmp, path)  # whole or not at all
    if shutil.which("ffmpeg"):
        tmp = os.path.join(out_dir, ".motion.tmp.mp4")
        anim.save(tmp, writer=FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"]))
        os.replace(tmp, os.path.join(out_dir, "motion.mp4"))
    plt.close(fig)
    return frames


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--out", default=None, help="output directory (default: the run directory)")
    parser.add_argument("--animate", action="store_true", help="also write motion.gif (and motion.mp4 with ffmpeg)")
    parser.add_argument("--fps", type=int, default=20, help="animation: frames per second of motion time (default 20)")
    parser.add_argument("--max-frames", type=int, default=60, help="animation: at most this many frames (default 60)")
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
    if args.animate:
        frames = animate(summary, cols, out_dir, max(1, args.fps), max(2, args.max_frames))
        print(f"{os.path.join(out_dir, 'motion.gif')}: {frames} frames")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
