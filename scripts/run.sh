#!/usr/bin/env bash
# Quick start 1: set up, build, and run the main job on the bundled default problem.
# Arguments go to ocp_group (default: --method pmp data/paper_two_robots.yaml --out out).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
if (($#)); then
  exec build/ocp_group "$@"
else
  exec build/ocp_group --method pmp data/paper_two_robots.yaml --out out
fi
