#!/usr/bin/env bash
# The default run on irregular obstacle fields (docs/results.md, "The default run on irregular
# fields"): bench/irregular_fields.py's fields FIRST..LAST-1, each run twice with the defaults
# (direct method, 2 threads, seed 1): `--constraints soft` (the paper's penalised J alone) and the
# default (the hard fallback when the soft winner breaks the tolerance); then the table.
#   bench/run_irregular_fields.sh [OUT_DIR] [FIRST] [LAST] [TIMEOUT_SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-bench-out/irregular}
first=${2:-1}
last=${3:-11}
limit=${4:-600}
exe=${OCP_GROUP_EXE:-build/ocp_group}
mkdir -p "$out/layouts"
python3 bench/irregular_fields.py "$first" "$last" "$out/layouts" >/dev/null
for f in "$out"/layouts/field*.yaml; do
  name=$(basename "$f" .yaml)
  for mode in soft default; do
    extra=()
    [[ $mode == soft ]] && extra=(--constraints soft)
    echo "== $name $mode" >&2
    set +e
    timeout --signal=TERM --kill-after=30 "$limit" "$exe" --method direct "$f" "${extra[@]}" --threads 2 --seed 1 \
      --out "$out/runs/$name-$mode" --quiet > "$out/$name-$mode.log" 2>&1
    echo "$name $mode exit=$?" >&2
    set -e
  done
done
python3 bench/irregular_report.py "$out"
