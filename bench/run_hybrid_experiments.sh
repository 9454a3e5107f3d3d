#!/usr/bin/env bash
# The hybrid solve (search + NLP refinement + verification) with default settings, as issue targets
# measure it, and writes docs/results.md with figures in docs/figures/refined-*.
#
#   bench/run_hybrid_experiments.sh           # 10 seeds per series on the paper's problem (~3 min)
#   bench/run_hybrid_experiments.sh --quick   # 3 seeds
#
# Series (seeds 1..N, 2 threads, every run verified by CVODE at rtol 1e-10):
#   direct-soft, direct-hard, pmp-soft   the paper's problem
#   layout-*                             the other problems in data/, 1–2 seeds each
set -euo pipefail
cd "$(dirname "$0")/.."
runs=10
[[ "${1:-}" == "--quick" ]] && runs=3
out=${OUT:-results-hybrid}
scripts/setup.sh >/dev/null
scripts/build.sh >/dev/null
mkdir -p "$out"
cp build/ocp_group "$out/ocp_group"
exe=$out/ocp_group

series() {  # name runs problem [options]
  local name=$1 n=$2 file=$3
  shift 3
  echo "== $name: $n runs $*" >&2
  rm -rf "${out:?}/$name"
  "$exe" "$file" --runs "$n" --seed 1 --threads 2 --quiet --out "$out/$name" "$@" >"$out/$name.log"
}

series direct-soft $runs data/paper_two_robots.yaml --method direct
series direct-hard $runs data/paper_two_robots.yaml --method direct --constraints hard
series pmp-soft $runs data/paper_two_robots.yaml --method pmp
for f in single_robot three_robot_crossing; do
  series "layout-$f" 2 "data/$f.yaml" --method direct
done
for f in four_robot_swap eight_robot_circle; do
  series "layout-$f" 1 "data/$f.yaml" --method direct
done
/usr/bin/python3 bench/hybrid_report.py "$out" docs/results.md docs/figures
echo "wrote docs/results.md" >&2
