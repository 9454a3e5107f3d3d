#!/usr/bin/env bash
# Quick start 1: set up, build, and run the main job on the bundled default problem: the direct
# method on the paper's problem (a few seconds on 2 cores once built; of the two methods it is the one that
# reaches the targets, see docs/results.md), with its figures, into out/.
# Arguments, if any, go to ocp_group instead.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
scripts/install_python.sh
if (($#)); then
  exec build/ocp_group "$@"
fi
build/ocp_group --method direct data/paper_two_robots.yaml --out out
/usr/bin/python3 apps/ocp_group_plot.py out
echo "figures: out/trajectories.png, out/controls.png, out/control_*.png"
