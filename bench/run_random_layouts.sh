#!/usr/bin/env bash
# Generality of the default refinement: random layouts (bench/random_layouts.py), each solved with
# the defaults and with every start converged on the full grid (--screen-intervals 80, 16 search
# classes): does screening on the coarse grid keep the best basin, and at what cost?
#
#   bench/run_random_layouts.sh [FIRST LAST]   # seeds FIRST..LAST-1 (default 1..13); prints a table
set -euo pipefail
cd "$(dirname "$0")/.."
first=${1:-1} last=${2:-13}
out=${OUT:-results-random}
mkdir -p "$out"
/usr/bin/python3 bench/random_layouts.py "$first" "$last" "$out"
printf '| layout | robots | obstacles | default J | status | wall s | all starts, full grid J | wall s |\n|---|---|---|---|---|---|---|---|\n'
for f in "$out"/rand*.yaml; do
  b=$(basename "$f" .yaml)
  run() {  # tag options...
    local tag=$1
    shift
    local t0=$(date +%s.%N)
    build/ocp_group "$f" --method direct --seed 1 --threads 2 --quiet --out "$out/$b.$tag" "$@" >"$out/$b.$tag.log" 2>&1 || true
    echo "$(echo "$(date +%s.%N) - $t0" | bc)"
  }
  t_def=$(run default)
  t_all=$(run all --starts 16 --screen-intervals 80)
  J() { grep -m1 -o '^  J: [0-9.e+-]*' "$out/$b.$1/summary.yaml" 2>/dev/null | awk '{print $2}'; }
  st=$(grep -m1 -o '^status: [a-z_]*' "$out/$b.default/summary.yaml" | awk '{print $2}')
  printf '| %s | %s | %s | %s | %s | %.1f | %s | %.1f |\n' "$b" "$(grep -c 'name:' "$f")" "$(grep -c 'center:' "$f")" \
    "$(J default)" "$st" "$t_def" "$(J all)" "$t_all"
done
