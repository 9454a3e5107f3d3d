#!/usr/bin/env python3
"""Turns the series of bench/run_hybrid_experiments.sh into docs/results.md (and figures).

    python3 bench/hybrid_report.py RESULTS_DIR docs/results.md docs/figures
"""
import os
import shutil
import statistics
import subprocess
import sys

import yaml

from results_report import load_series  # noqa: E402  (same run-directory layout)


def load(root, name):
    """The runs of a series: run-NN/ directories, or the one run of a --runs 1 series."""
    runs = load_series(root, name)
    single = os.path.join(root, name, "summary.yaml")
    if not runs and os.path.isfile(single):
        with open(single) as f:
            s = yaml.safe_load(f)
        s["_dir"] = os.path.join(root, name)
        runs = [s]
    return runs

J_STAR, J_TARGET = 1.7445, 1.762          # soft optimum (independent reference) and the 1 % target
TF_HARD_STAR, TF_HARD_TARGET = 1.779, 1.797
BOUNDS = {  # independent lower bounds of t_f: each robot alone in free space (docs/results.md)
    "layout-single_robot": ("closed form T*", 0.720822),
    "layout-three_robot_crossing": ("r1 alone, (10 + π)/10", 1.314159),
    "layout-four_robot_swap": ("each alone, (14.142 + π/2)/10", 1.571292),
    "layout-eight_robot_circle": ("each alone, (16 + π)/10 for the vertical pair", 1.914159),
}


def winner_route(s):
    r = s.get("refinement") or {}
    w = r.get("winner", -1)
    starts = r.get("starts") or []
    return starts[w]["route"] if 0 <= w < len(starts) else "-"


def row(s):
    v = s["verified"]
    return {
        "seed": s["seed"], "status": s["status"], "J": v["J"], "t_f": v["t_f"], "nlp_t_f": s["t_f"],
        "clear": v["min_obstacle_clearance"], "dist": v["min_robot_distance"], "wall": s["wall_seconds"],
        "search_J": (s.get("refinement") or {}).get("search_J", float("nan")), "route": winner_route(s),
    }


def fmt(x, p=4):
    return "inf" if isinstance(x, str) else f"{x:.{p}f}"


def main():
    root, out_md, fig_dir = sys.argv[1], sys.argv[2], sys.argv[3]
    lines = ["# Results: the hybrid solve", "",
             "Produced by `bench/run_hybrid_experiments.sh` on this 2-core VM (`ocp_group … --runs N --seed 1",
             "--threads 2`, default settings: search with the route archive; IPOPT refinement, every start (8",
             "search classes, the geometric starts) screened on the coarse grid and the best converged on",
             "the full grid; CVODE verification at rtol 1e-10). Every J, t_f and",
             "clearance below is the **verified** one. Wall time is per run, search + refinement +",
             "verification + output. The paper's pure-SOMA experiments are in",
             "[paper-experiments.md](paper-experiments.md) (`--refine none` reproduces them); random",
             "layouts against every start on the full grid in [random-layouts.md](random-layouts.md).", ""]
    paper = [("direct-soft", "direct, soft (J)"), ("direct-hard", "direct, hard (t_f)"), ("pmp-soft", "pmp, soft (J)")]
    lines += ["## The paper's problem", "",
              f"Reference: soft J* = {J_STAR} (t_f = 1.7338), hard t_f* ≈ {TF_HARD_STAR} (CasADi + IPOPT, many starts).", "",
              "| series | runs | on target | best | median | worst | median wall s | max wall s |",
              "|---|---|---|---|---|---|---|---|"]
    best_dirs = {}
    for name, label in paper:
        runs = [row(s) for s in load(root, name)]
        if not runs:
            continue
        hard = name.endswith("hard")
        key = "t_f" if hard else "J"
        vals = [r[key] for r in runs]
        if hard:
            ok = sum(1 for r in runs if r["t_f"] <= TF_HARD_TARGET and r["clear"] >= 0 and r["dist"] >= 2.0 - 1e-9)
            target = f"t_f ≤ {TF_HARD_TARGET}, clearance ≥ 0"
        else:
            ok = sum(1 for r in runs if r["J"] <= J_TARGET)
            target = f"J ≤ {J_TARGET}"
        walls = [r["wall"] for r in runs]
        lines.append(f"| {label} | {len(runs)} | {ok}/{len(runs)} ({target}) | {min(vals):.5f} | "
                     f"{statistics.median(vals):.5f} | {max(vals):.5f} | {statistics.median(walls):.1f} | {max(walls):.1f} |")
        best_dirs[name] = min(load(root, name), key=lambda s: s["verified"][key])["_dir"]
    lines += ["", "Per run:", ""]
    for name, label in paper:
        runs = [row(s) for s in load(root, name)]
        if not runs:
            continue
        lines += [f"### {label}", "", "| seed | status | search J | verified J | t_f | min clearance | min distance | wall s | winning start |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in runs:
            lines.append(f"| {r['seed']} | {r['status']} | {r['search_J']:.3f} | {r['J']:.5f} | {r['t_f']:.5f} | "
                         f"{fmt(r['clear'])} | {fmt(r['dist'])} | {r['wall']:.1f} | {r['route']} |")
        lines.append("")
    pmp = [s for s in load(root, "pmp-soft") if s.get("extremal")]
    if pmp:
        x = [s["extremal"] for s in pmp]
        lines += ["### The PMP extremal of the pmp series", "",
                  "| runs | converged and adopted | residual (max) | H_ε drift (max) | Newton iterations (max) | J − NLP J | max state distance to the NLP | share of samples on singular arcs | NLP bang controls with the sign of σ |",
                  "|---|---|---|---|---|---|---|---|---|",
                  f"| {len(x)} | {sum(1 for e in x if e['adopted'])} | {max(e['residual'] for e in x):.1e} | "
                  f"{max(e['hamiltonian_drift'] for e in x):.1e} | {max(e['newton_iterations'] for e in x)} | "
                  f"{statistics.median(e['J_difference_to_nlp'] for e in x):.2e} | {statistics.median(e['max_state_distance_to_nlp'] for e in x):.3f} | "
                  f"{statistics.median(e['singular_fraction'] for e in x):.2f} | {statistics.median(e['nlp_sign_agreement'] for e in x):.3f} |", ""]
    lines += ["## Other layouts (data/)", "",
              "Files that give only the problem: the time scale comes from the layout. The bound is an",
              "independent lower bound on t_f (each robot alone in free space, by the closed form of",
              "docs/method.md; it ignores obstacles and the other robots). t_f is the solution's, with",
              "the targets reached exactly; the verified t_f is where the replay's early stop (Σδ < ε,",
              "tested every 0.01 s) ends it, so it can fall a grid step short of the bound.", "",
              "| problem | runs | status | verified J | t_f | verified t_f | lower bound of t_f | t_f / bound | min clearance | min distance (d) | wall s |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, (what, bound) in BOUNDS.items():
        for s in load(root, name):
            r = row(s)
            d = s["settings"]["min_distance"]
            lines.append(f"| {name[7:]} | seed {r['seed']} | {r['status']} | {r['J']:.5f} | {r['nlp_t_f']:.5f} | {r['t_f']:.5f} | "
                         f"{bound:.5f} ({what}) | {r['nlp_t_f'] / bound:.4f} | {fmt(r['clear'])} | {fmt(r['dist'])} ({d}) | {r['wall']:.1f} |")
            best_dirs.setdefault(name, s["_dir"])
    lines += [""] + kept_sections(out_md, lines) + ["## Figures", ""]
    os.makedirs(fig_dir, exist_ok=True)
    for name, d in best_dirs.items():
        target = os.path.join(fig_dir, "refined-" + name)
        os.makedirs(target, exist_ok=True)
        subprocess.run(["/usr/bin/python3", "apps/ocp_group_plot.py", d, "--out", target], check=True,
                       stdout=subprocess.DEVNULL)
        for extra in os.listdir(target):
            if extra.startswith("control_"):
                os.remove(os.path.join(target, extra))
        extra = "".join(f" [{what}](figures/refined-{name}/{what}.png)" for what in ("switching", "hamiltonian")
                        if os.path.isfile(os.path.join(target, what + ".png")))
        lines.append(f"- {name}: ![{name} trajectories](figures/refined-{name}/trajectories.png) "
                     f"[controls](figures/refined-{name}/controls.png){extra}")
    with open(out_md + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    shutil.move(out_md + ".tmp", out_md)


def kept_sections(out_md, generated):
    """The sections of an existing report that this script does not write (hand-written ones, such
    as the hard series' analysis), in their order, so that a rerun keeps them."""
    if not os.path.isfile(out_md):
        return []
    ours = {line for line in generated if line.startswith("## ")} | {"## Figures"}
    kept, keep = [], False
    with open(out_md) as f:
        for line in f.read().splitlines():
            if line.startswith("## "):
                keep = line not in ours
            if keep:
                kept.append(line)
    if kept and kept[-1] != "":
        kept.append("")
    return kept


if __name__ == "__main__":
    main()
