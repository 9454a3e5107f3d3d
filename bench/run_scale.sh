#!/usr/bin/env bash
# The scaling benchmark: growing groups of our own layout kinds (bench/scale_layouts.py), each run
# with the defaults (direct method, 2 threads, one seed), as a user would; then bench/scale_report.py
# prints the growth table (wall seconds per stage against M) and which kind of start won.
#   bench/run_scale.sh [OUT_DIR] [TIMEOUT_SECONDS] [LAYOUT_GLOB]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-bench-out/scale}
limit=${2:-900}
glob=${3:-*}
exe=${OCP_GROUP_EXE:-build/ocp_group}
mkdir -p "$out/layouts"
python3 bench/scale_layouts.py "$out/layouts" >/dev/null
for f in "$out"/layouts/$glob.yaml; do
  name=$(basename "$f" .yaml)
  echo "== $name" >&2
  start=$(date +%s.%N)
  set +e
  timeout --signal=TERM --kill-after=30 "$limit" "$exe" --method direct "$f" --threads 2 --seed 1 \
    --out "$out/runs/$name" --quiet > "$out/$name.log" 2>&1
  code=$?
  set -e
  end=$(date +%s.%N)
  echo "$name exit=$code wall=$(echo "$end - $start" | bc)" | tee -a "$out/times.txt" >&2
done
python3 bench/scale_report.py "$out"
