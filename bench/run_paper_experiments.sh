#!/usr/bin/env bash
# Reruns the paper's experiments (pure SOMA, --refine none) and writes docs/paper-experiments.md.
#
#   bench/run_paper_experiments.sh            # the paper's budgets (about 20 minutes on 2 cores)
#   bench/run_paper_experiments.sh --quick    # 1/8 of the generations, 3 runs each: a few minutes
#
# Series (seeds 1..N, all threads; every run verified independently by CVODE at rtol 1e-10):
#   pmp-rk4, direct-rk4              the paper's settings; RK4 (dt 0.01, sample and hold) searches
#   pmp-classical, direct-classical  the same with beta = 0 (classical SOMA)
#   pmp-restart, direct-restart      the same with our stagnation restarts (optimizer.restart_generations)
#   pmp-rk4-10x                      the PMP search with 10 times the paper's generations: does more
#                                    budget reach the paper's J = 2.113?
#   {pmp,direct}-{cvode,rk4}-quarter CVODE against RK4 as search integrator at a quarter of the budget
#                                    (CVODE costs ~10x more per evaluation)
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
[[ "${1:-}" == "--quick" ]] && quick=1
out=${OUT:-results}
scripts/setup.sh >/dev/null
scripts/build.sh >/dev/null
mkdir -p "$out"
# Work on copies, so that rebuilding or editing the tree during a long run changes nothing.
cp build/ocp_group "$out/ocp_group"
cp data/paper_two_robots.yaml "$out/paper.yaml"
exe=$out/ocp_group
problem=$out/paper.yaml
sed 's/^  beta: 0.2 *$/  beta: 0.0/' "$problem" > "$out/classical.yaml"
grep -q '^  beta: 0.0' "$out/classical.yaml" || { echo "could not make the beta = 0 problem"; exit 1; }

if ((quick)); then
  runs=3; restart_runs=2; quarter_runs=2; pmp_gen=32; direct_gen=128; div=8
else
  runs=10; restart_runs=5; quarter_runs=3; pmp_gen=256; direct_gen=1024; div=1
fi

series() {  # name method integrator problem runs generations [extra options]
  local name=$1 method=$2 integrator=$3 file=$4 n=$5 gens=$6
  shift 6
  echo "== $name: $n runs, $gens generations $*" >&2
  rm -rf "${out:?}/$name"
  "$exe" --method "$method" --integrator "$integrator" --runs "$n" --seed 1 --generations "$gens" \
    --refine none --quiet --out "$out/$name" "$@" "$file" >"$out/$name.log"
}

series pmp-rk4 pmp rk4 "$problem" $runs $pmp_gen
series direct-rk4 direct rk4 "$problem" $runs $direct_gen
series pmp-classical pmp rk4 "$out/classical.yaml" $runs $pmp_gen
series direct-classical direct rk4 "$out/classical.yaml" $runs $direct_gen
series pmp-restart pmp rk4 "$problem" $restart_runs $pmp_gen --restart-generations $((24 / div + 1))
series pmp-rk4-10x pmp rk4 "$problem" $runs $((pmp_gen * 10))
series direct-restart direct rk4 "$problem" $restart_runs $direct_gen --restart-generations $((96 / div + 1))
series pmp-rk4-quarter pmp rk4 "$problem" $quarter_runs $((pmp_gen / 4))
series pmp-cvode-quarter pmp cvode "$problem" $quarter_runs $((pmp_gen / 4))
series direct-rk4-quarter direct rk4 "$problem" $quarter_runs $((direct_gen / 4))
series direct-cvode-quarter direct cvode "$problem" $quarter_runs $((direct_gen / 4))

/usr/bin/python3 bench/results_report.py "$out" docs/paper-experiments.md docs/figures $quick
echo "wrote docs/paper-experiments.md" >&2
