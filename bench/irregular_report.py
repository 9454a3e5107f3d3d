#!/usr/bin/env python3
"""The table of bench/run_irregular_fields.sh: per field, the soft run against the default run.

irregular_report.py DIR reads DIR/runs/fieldNN-{soft,default}/summary.yaml.
"""
import os, statistics, sys

import yaml


def summary(path):
    try:
        with open(os.path.join(path, "summary.yaml")) as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError):
        return None


def main(out):
    runs = os.path.join(out, "runs")
    names = sorted({d.rsplit("-", 1)[0] for d in os.listdir(runs)})
    print("| field | soft: status | soft t_f | soft min clearance | soft wall s | default: status | t_f | "
          "min clearance | fallback | wall s | wall ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    ratios, kept = [], 0
    for n in names:
        s, d = summary(os.path.join(runs, n + "-soft")), summary(os.path.join(runs, n + "-default"))
        if not s or not d:
            print(f"| {n} | {'missing' if not s else s['status']} | | | | {'missing' if not d else d['status']} | | | | | |")
            continue
        sv, dv = s.get("verified", {}), d.get("verified", {})
        fb = "yes" if (d.get("refinement") or {}).get("hard_fallback") else "no"
        r = d["wall_seconds"] / s["wall_seconds"]
        ratios.append(r)
        kept += bool((dv.get("constraints") or {}).get("kept")) and d["status"] in ("locally_optimal", "solved")
        print(f"| {n} | {s['status']} | {sv.get('t_f', float('nan')):.6g} | {sv.get('min_obstacle_clearance', float('nan')):.3g} | "
              f"{s['wall_seconds']:.1f} | {d['status']} | {dv.get('t_f', float('nan')):.6g} | "
              f"{dv.get('min_obstacle_clearance', float('nan')):.3g} | {fb} | {d['wall_seconds']:.1f} | {r:.2f} |")
    if ratios:
        print(f"\ndefault runs that keep every constraint: {kept} of {len(ratios)}; wall default/soft: median "
              f"{statistics.median(ratios):.2f}, max {max(ratios):.2f}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "bench-out/irregular")
