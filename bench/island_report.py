#!/usr/bin/env python3
"""Rows and table of bench/run_island_experiments.sh.

--row DIR ISLANDS SEED TOPOLOGY TARGET: one CSV row from a run's summary.yaml and log.csv (the time
to reach TARGET is read from the best island's log: its first generation with best <= TARGET).
--table CSV TOTAL TARGET: the medians over the seeds, one line per (islands, topology)."""
import csv
import statistics
import sys

import yaml


def row(directory, islands, seed, topology, target):
    with open(f"{directory}/summary.yaml") as f:
        s = yaml.safe_load(f)
    isl = s.get("islands", {})
    reached = ""
    with open(f"{directory}/log.csv") as f:
        for r in csv.DictReader(f):
            if float(r["best"]) <= float(target):
                reached = r["wall_seconds"]
                break
    print(",".join(str(v) for v in [islands, seed, topology, s["evaluations"], s["J"], s["wall_seconds"],
                                    isl.get("communication_seconds", 0), isl.get("migrations", 0),
                                    isl.get("bytes_per_migration", 0), reached]))


def table(path, total, target):
    groups = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            groups.setdefault((int(r["islands"]), r["topology"]), []).append(r)
    print(f"total budget {total} evaluations, target J <= {target}; medians over the seeds")
    print("| islands | topology | seeds | best J | wall s | reached target | time to target s | comm. share | migrations | bytes/migration |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (p, topo), rs in sorted(groups.items()):
        med = lambda key: statistics.median(float(r[key]) for r in rs)
        times = [float(r["time_to_target"]) for r in rs if r["time_to_target"]]
        share = statistics.median(float(r["communication_seconds"]) / float(r["wall_seconds"]) for r in rs)
        print(f"| {p} | {topo if p > 1 else '-'} | {len(rs)} | {med('J'):.4f} | {med('wall_seconds'):.2f} | "
              f"{len(times)}/{len(rs)} | {statistics.median(times) if times else float('nan'):.2f} | "
              f"{100 * share:.1f} % | {med('migrations'):.0f} | {med('bytes_per_migration'):.0f} |")


if __name__ == "__main__":
    if sys.argv[1] == "--row":
        row(*sys.argv[2:7])
    else:
        table(*sys.argv[2:5])
