#!/usr/bin/env bash
# The island model against one population at the same total budget: 1, 2 and 4 islands (MPI ranks,
# oversubscribed where the machine has fewer cores), each island a population of 32 with
# TOTAL / islands evaluations, one thread per rank; several seeds. Writes bench/out/islands/
# results.csv and prints the table of bench/island_report.py (medians over the seeds).
# Usage: bench/run_island_experiments.sh [TOTAL_EVALUATIONS] [SEEDS] [TARGET_J]
set -euo pipefail
cd "$(dirname "$0")/.."
total=${1:-120000} seeds=${2:-5} target=${3:-7.5}
exe=build/ocp_group
out=bench/out/islands
rm -rf "$out" && mkdir -p "$out"
mpi=(mpirun --oversubscribe)
[[ $(id -u) == 0 ]] && mpi+=(--allow-run-as-root)
echo "islands,seed,topology,evaluations,J,wall_seconds,communication_seconds,migrations,bytes_per_migration,time_to_target" \
  >"$out/results.csv"
for islands in 1 2 4; do
  for topology in ring all; do
    ((islands == 1)) && [[ $topology == all ]] && continue
    for seed in $(seq 1 "$seeds"); do
      dir=$out/p$islands-$topology-s$seed
      problem=$out/problem-$topology.yaml
      # The bundled problem with the schedule: every 8 generations, 2 migrants.
      { cat data/paper_two_robots.yaml; printf 'islands:\n  migration_interval: 8\n  migrants: 2\n  topology: %s\n' "$topology"; } >"$problem"
      "${mpi[@]}" -np "$islands" "$exe" "$problem" --method pmp --refine none --quiet --threads 1 --seed "$seed" \
        --generations 100000 --max-evaluations $((total / islands)) --out "$dir" >/dev/null
      python3 bench/island_report.py --row "$dir" "$islands" "$seed" "$topology" "$target" >>"$out/results.csv"
    done
  done
done
python3 bench/island_report.py --table "$out/results.csv" "$total" "$target"
