#!/usr/bin/env python3
"""The scaling benchmark's table (bench/run_scale.sh): per layout the group size, wall seconds per
stage (search, screening, finalists, total), the status, J, and the kind of start that won."""
import os
import sys

import yaml


def kind(route):
    if route.endswith("_hard"):
        return kind(route[: -len("_hard")]) + " (hard fallback)"
    if route.startswith("keep_"):
        return "keep_left/right" + (" (searched pace)" if "searched" in route else "")
    if route.startswith("priority_"):
        return "priority"
    if route.startswith("rollout_"):
        return "rollout"
    return "search class"


def main():
    out = sys.argv[1]
    times = {}
    if os.path.exists(os.path.join(out, "times.txt")):
        for line in open(os.path.join(out, "times.txt")):
            parts = line.split()
            times[parts[0]] = (parts[1], float(parts[2].split("=")[1]))
    rows = []
    wins = {}
    for name in sorted(times):
        summary = os.path.join(out, "runs", name, "summary.yaml")
        code, wall = times[name]
        if not os.path.exists(summary):
            rows.append(f"| {name} | | | | | {wall:.1f} | no result ({code}) | | |")
            continue
        s = yaml.safe_load(open(summary))
        r = s.get("refinement", {})
        robots = len(s["settings"]["robots"]) if "settings" in s else ""
        search = s.get("search_seconds", "")
        winner = r.get("winner", -1)
        route = r["starts"][winner]["route"] if winner is not None and winner >= 0 else "-"
        k = kind(route) if winner is not None and winner >= 0 else "-"
        wins[k] = wins.get(k, 0) + 1
        def f(v):
            try:
                return f"{float(v):.1f}"
            except (TypeError, ValueError):
                return ""
        rows.append(f"| {name} | {robots} | {f(search)} | {f(r.get('screen_seconds'))} | {f(r.get('converge_seconds'))} | "
                    f"{wall:.1f} | {s['status']} | {float(s['J']):.5f} | {k} |")
    print("| layout | M | search s | screening s | finalists s | wall s | status | J | winning start |")
    print("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print()
    print("wins by kind of start: " + ", ".join(f"{k} {v}" for k, v in sorted(wins.items())))


if __name__ == "__main__":
    main()
