#!/usr/bin/env python3
"""Turns the series written by bench/run_paper_experiments.sh into docs/results.md."""
import os
import shutil
import statistics
import subprocess
import sys

import yaml

PAPER = {
    "pmp": {"J": 1.989 + 0.1238, "t_f": 1.989, "F": 0.1238, "evals": 294944, "wall": 120.0},
    "direct": {"J": None, "t_f": 2.04, "F": None, "evals": 1179680, "wall": 19 * 60.0},
}
TARGET_J = {"pmp": 2.113, "direct": 2.047}
TARGET_WALL = {"pmp": 10.0, "direct": 20.0}


def load_series(root, name):
    d = os.path.join(root, name)
    if not os.path.isdir(d):
        return []
    runs = []
    for r in sorted(os.listdir(d)):
        p = os.path.join(d, r, "summary.yaml")
        if os.path.isfile(p):
            with open(p) as f:
                s = yaml.safe_load(f)
            s["_dir"] = os.path.join(d, r)
            runs.append(s)
    return runs


def fmt(x, digits=4):
    return "–" if x is None else f"{x:.{digits}f}"


def triple(values, digits=4):
    if not values:
        return "–"
    return f"{fmt(min(values), digits)} / {fmt(statistics.median(values), digits)} / {fmt(max(values), digits)}"


def row(name, runs):
    if not runs:
        return f"| {name} | 0 | | | | | | | | | |"
    J = [r["J"] for r in runs]
    vJ = [r["verified"]["J"] for r in runs]
    tf = [r["t_f"] for r in runs]
    sd = [r["terminal_error"] for r in runs]
    clear = [r["verified"]["min_obstacle_clearance"] for r in runs]
    dist = [r["verified"]["min_robot_distance"] for r in runs]
    wall = [r["wall_seconds"] for r in runs]
    eps = [r["evaluations"] / r["wall_seconds"] for r in runs]
    solved = sum(r["status"] == "solved" for r in runs)
    return (f"| {name} | {len(runs)} | {triple(J)} | {triple(vJ)} | {triple(tf)} | {triple(sd)} | "
            f"{fmt(min(clear), 3)} | {fmt(min(dist), 3)} | {fmt(statistics.median(wall), 1)} | "
            f"{statistics.median(eps):,.0f} | {solved}/{len(runs)} |")


def best(runs):
    return min(runs, key=lambda r: r["verified"]["J"]) if runs else None


def main(root, doc, fig_dir, quick):
    quick = quick == "1"
    names = ["pmp-rk4", "pmp-classical", "pmp-restart", "pmp-rk4-10x", "direct-rk4", "direct-classical",
             "direct-restart", "pmp-rk4-quarter", "pmp-cvode-quarter", "direct-rk4-quarter", "direct-cvode-quarter"]
    series = {n: load_series(root, n) for n in names}
    os.makedirs(fig_dir, exist_ok=True)
    lines = ["# Results: the paper's experiments on this machine", ""]
    lines.append("Written by `bench/run_paper_experiments.sh" + (" --quick" if quick else "") + "` "
                 "(2 cores; every run verified independently by CVODE at rtol 1e-10). "
                 + ("**Quick mode: 1/8 of the paper's generations and 2–3 runs per series.**" if quick else
                    "The paper's budgets: PMP 256 generations (294,944 evaluations), direct 1024 "
                    "(1,179,680); 10 runs per series (5 with restarts); `pmp-rk4-10x` gives the PMP search 10 times "
                    "the paper's generations; the `-quarter` series compare the "
                    "search integrators at a quarter of the budget, 3 runs each. `solved` counts the runs "
                    "that reach the targets and keep the constraints within the tolerance (5 % of a radius "
                    "and of d), verified."))
    lines.append("")
    lines.append("Columns give best / median / worst over the runs. J is the search's value, verified J the "
                 "independent re-simulation's; clearance is the smallest distance to an obstacle edge over "
                 "all runs (negative: the robot cuts into it), robot distance the smallest distance between "
                 "the robots (d = 2).")
    lines.append("")
    lines.append("| series | runs | J | verified J | t_f | Σδ | min clearance | min robot distance | "
                 "median wall s | evaluations/s | solved |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for n in names:
        lines.append(row(n, series[n]))
    lines.append("")
    lines.append("## Against the paper")
    lines.append("")
    lines.append("| method | paper | best verified J here | target | median wall s here | paper wall s | wall target |")
    lines.append("|---|---|---|---|---|---|---|")
    for method in ("pmp", "direct"):
        runs = series[f"{method}-rk4"]
        b = best(runs)
        paper = PAPER[method]
        paper_text = (f"t_f {paper['t_f']}, F {paper['F']}, J {paper['J']:.3f}" if paper["J"] else f"t_f ≈ {paper['t_f']}")
        wall = statistics.median(r["wall_seconds"] for r in runs) if runs else None
        lines.append(f"| {method} | {paper_text} | {fmt(b['verified']['J'] if b else None)} | < {TARGET_J[method]} | "
                     f"{fmt(wall, 1)} | {paper['wall']:.0f} | ≤ {TARGET_WALL[method]:.0f} |")
    lines.append("")
    for n in ("pmp-rk4", "direct-rk4"):
        b = best(series[n])
        if not b:
            continue
        subprocess.run(["/usr/bin/python3", "apps/ocp_group_plot.py", b["_dir"], "--out", os.path.join(fig_dir, n)],
                       check=True)
        lines.append(f"### Best {n} run (seed {b['seed']})")
        lines.append("")
        lines.append(f"J = {b['J']:.4f} (verified {b['verified']['J']:.4f}), t_f = {b['t_f']:.4f}, "
                     f"Σδ = {b['terminal_error']:.4g}, P_φ = {b['P_phi']:.4g}, P_χ = {b['P_chi']:.4g}, "
                     f"status {b['status']}. Best vector: `{', '.join(f'{v:.6g}' for v in b['best_vector'])}`")
        lines.append("")
        lines.append(f"![{n} trajectories](figures/{n}/trajectories.png)")
        lines.append(f"![{n} controls](figures/{n}/controls.png)")
        lines.append("")
    # A hand-written "## Reading" section of an earlier report is kept.
    reading = ""
    if os.path.isfile(doc):
        with open(doc) as f:
            old = f.read()
        if "\n## Reading" in old:
            reading = old[old.index("\n## Reading") + 1:]
    with open(doc + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n" + (("\n" + reading) if reading else ""))
    os.replace(doc + ".tmp", doc)


if __name__ == "__main__":
    main(*sys.argv[1:5])
