#!/usr/bin/env bash
# The MPI island model through the command, on a small budget: check_mpi.sh EXE SCENARIO WORK_DIR
# [FAULTS_EXE]. FAULTS_EXE (ocp_group_mpi_faults, tests/mpi_faults_main.cpp) is the command with a
# fault injected, for rank_exits and refine_task_throws.
#   reproducible  two runs of 2 islands give the same result
#   one_rank      mpirun -np 1 gives exactly the result of a plain start
#   rank_exits    rank 1 leaving at generation 2 ends every rank, naming the rank, without a hang
#   runs_spread   --mpi runs --runs 3 over 2 ranks writes what a local series writes
#   sigterm       SIGTERM to mpirun mid-search: the ranks end by themselves, before mpirun's SIGKILL,
#                 rank 0 having written the output whole with `signal:`; mpirun's own exit code is 1
#   refine_spread the refinement's NLP solves spread over 2 ranks give what rank 0 alone gives after
#                 the same 2-island search, and summary.yaml says 2 ranks refined; on 1 rank (the
#                 MPI task runner with one rank) the refinement gives what a plain start gives
#   refine_sigterm  SIGTERM to mpirun while 2 ranks screen the refinement's starts: every rank
#                 stops at the same batch, before mpirun's SIGKILL, rank 0 writes `signal:`
#   refine_task_throws  every refinement task on rank 1 throws: those starts fail on every rank, the
#                 others go on, and the run ends with rank 0's tasks' result
#   refused_without_mpi  a build without MPI refuses mpirun -np 2 (exit 1, the reason, nothing written)
set -euo pipefail
exe=$1 scenario=$2 work=$3 faults=${4:-}
rm -rf "$work" && mkdir -p "$work"
mpi=(mpirun -np 2 --oversubscribe)
[[ $(id -u) == 0 ]] && mpi+=(--allow-run-as-root)
args=(--method pmp --generations 24 --refine none --quiet --threads 1 --seed 5)
# The search's result: the best vector and the search's J, without times and command lines.
result() { grep -A40 '^best_vector:' "$1/summary.yaml" | sed '/^parameter_names/q'; grep '^J:' "$1/summary.yaml"; }
fail() { echo "check_mpi $scenario: $*" >&2; exit 1; }
# summary.yaml's top-level block KEY (its indented lines).
block() { awk -v k="$2:" '$0 == k { on = 1; next } on && /^[^ ]/ { exit } on' "$1/summary.yaml"; }
# Whether block KEY of DIR has a line matching PATTERN (grep reads it whole: no SIGPIPE to awk under pipefail).
in_block() { block "$1" "$2" | grep -- "$3" >/dev/null; }
# SIGTERM to mpirun ($pid), then wait up to POLLS × 0.05 s for it to end: sets took (seconds) and rc,
# prints the run's stderr, and fails if mpirun or a rank is still running.
terminate_and_wait() {
  local polls=$1 sent i
  kill -TERM $pid
  sent=$(date +%s.%N)
  for ((i = 0; i < polls; ++i)); do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
  took=$(awk -v a="$sent" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  if kill -0 $pid 2>/dev/null; then
    kill -KILL $pid
    fail "mpirun still running ${took} s after SIGTERM"
  fi
  set +e
  wait $pid
  rc=$?
  set -e
  grep -v generation "$work/stderr" || true
  echo "mpirun ended ${took} s after SIGTERM (ranks' SIGTERM at ${T} s, SIGKILL at $((2 * T)) s), exit code $rc"
  ! pgrep -f -- "--out $work/out" >/dev/null || fail "a rank is still running"
}
# The refinement's result: every start's screening and final solve, without times and the ranks.
refined() { block "$1" refinement | grep -v -e 'seconds' -e '^  ranks:' -e '^  processes:'; grep '^J:' "$1/summary.yaml"; }

case $scenario in
  reproducible)
    "${mpi[@]}" "$exe" "${args[@]}" --out "$work/a"
    "${mpi[@]}" "$exe" "${args[@]}" --out "$work/b"
    grep -q '^  ranks: 2' "$work/a/summary.yaml" || fail "summary.yaml does not record 2 ranks"
    grep -q '^  migrations: 1' "$work/a/summary.yaml" || fail "no migration at generation 16 of 24"
    diff <(result "$work/a") <(result "$work/b") || fail "two runs differ"
    ;;
  one_rank)
    "${mpi[@]/2/1}" "$exe" "${args[@]}" --out "$work/mpi"
    "$exe" "${args[@]}" --out "$work/plain"
    grep -q '^  ranks: 1' "$work/mpi/summary.yaml" || fail "summary.yaml does not record 1 rank"
    diff <(result "$work/mpi") <(result "$work/plain") || fail "one rank differs from a plain start"
    ;;
  rank_exits)
    set +e
    [[ -n $faults ]] || fail "no fault driver given"
    "${mpi[@]}" "$faults" exit-rank 1:2 "${args[@]/24/100000}" --out "$work/out" 2>"$work/stderr"
    rc=$?
    set -e
    cat "$work/stderr"
    ((rc != 0)) || fail "the job succeeded though rank 1 left"
    grep -q 'rank 1 of 2: leaving after generation 2' "$work/stderr" || fail "no message naming rank 1"
    [[ ! -e "$work/out" ]] || fail "an output directory was written"
    ;;
  runs_spread)
    "${mpi[@]}" "$exe" "${args[@]}" --mpi runs --runs 3 --out "$work/mpi"
    "$exe" "${args[@]}" --runs 3 --out "$work/plain"
    for run in run-01 run-02 run-03; do
      for f in trajectory.csv summary.yaml log.csv; do [[ -f "$work/mpi/$run/$f" ]] || fail "$run/$f missing"; done
      cmp "$work/mpi/$run/trajectory.csv" "$work/plain/$run/trajectory.csv" || fail "$run/trajectory.csv differs"
      diff <(result "$work/mpi/$run") <(result "$work/plain/$run") || fail "$run differs"
    done
    # series.yaml names the output directory and the times; all else must agree.
    strip() { sed -e "s#$work/$2#OUT#g" -e 's/wall_seconds: [0-9.e+-]*//' "$1/series.yaml"; }
    diff <(strip "$work/mpi" mpi) <(strip "$work/plain" plain) || fail "series.yaml differs"
    diff <(ls "$work/mpi") <(ls "$work/plain") || fail "different files"
    ;;
  sigterm)
    # mpirun (OpenMPI 4.1) on SIGTERM: SIGCONT to every rank, SIGTERM T = odls_base_sigkill_timeout
    # seconds later, SIGKILL T seconds after that, then exit 1. The ranks stop within a generation
    # and exit by themselves, so mpirun ends soon after its SIGTERM, not after its SIGKILL (a rank
    # waiting in MPI_Finalize, which a signalled mpirun no longer answers, was still there at 2T).
    # T = 2 s here (10 s in the slower sanitized build) leaves a loaded machine time for a generation.
    T=2
    [[ -n ${OCP_GROUP_SANITIZED:-} ]] && T=10
    loud=(--method pmp --generations 100000000 --refine none --threads 1 --seed 5)  # progress on stderr
    "${mpi[@]}" --mca odls_base_sigkill_timeout $T "$exe" "${loud[@]}" --out "$work/out" \
      </dev/null >"$work/stdout" 2>"$work/stderr" &
    pid=$!
    # Mid-search: rank 0 has logged generation 0 (the signal handlers are in place).
    for ((i = 0; i < 1200; ++i)); do
      grep -q 'generation 0/' "$work/stderr" 2>/dev/null && break
      kill -0 $pid 2>/dev/null || break
      sleep 0.1
    done
    sleep 1
    terminate_and_wait 600
    ((rc == 1)) || fail "mpirun's exit code $rc, not 1 (OpenMPI's for a job it ended on a signal)"
    if [[ -n ${OCP_GROUP_SANITIZED:-} ]]; then
      # Sanitized ranks exit within a generation too, but mpirun was seen to notice only seconds later.
      echo "check_mpi sigterm: sanitized build, the end before mpirun's SIGKILL is not checked"
    else
      awk -v t="$took" -v k="$T" 'BEGIN { exit !(t < 1.9 * k) }' || fail "the ranks ended only at mpirun's SIGKILL"
    fi
    grep -q 'SIGTERM stopped the search; the best result so far is written' "$work/stderr" || fail "rank 0 did not say so"
    grep -q '^signal: SIGTERM stopped the search' "$work/out/summary.yaml" || fail "no signal: in summary.yaml"
    grep -q '^interrupted: true' "$work/out/summary.yaml" || fail "summary.yaml not interrupted"
    for f in trajectory.csv log.csv; do [[ -s "$work/out/$f" ]] || fail "$f missing"; done
    ! ls -d "$work"/.out.staging.* 2>/dev/null || fail "a staging directory is left"
    ;;
  refine_spread)
    # 8 generations: a search too short to migrate (every 16), so island 0 searches as a plain start
    # does; island 1 adds its own best routes to the starts, so 2 ranks are compared with 2 ranks.
    rargs=(--method direct "$(dirname "$0")/../data/paper_two_robots.yaml" --generations 8 --quiet --threads 1 --seed 5)
    "${mpi[@]}" "$exe" "${rargs[@]}" --out "$work/spread"
    "${mpi[@]}" "$exe" "${rargs[@]}" --mpi-refine rank0 --out "$work/rank0"
    in_block "$work/spread" refinement '^  ranks: 2' || fail "summary.yaml does not record 2 refining ranks"
    in_block "$work/rank0" refinement '^  ranks: 1' || fail "--mpi-refine rank0: not 1 refining rank"
    in_block "$work/spread" refinement '^  adopted: true' || fail "the refinement's winner is not adopted"
    grep "refined_J" "$work/spread/summary.yaml"
    diff <(refined "$work/rank0") <(refined "$work/spread") || fail "the spread refinement differs from rank 0's alone"
    "${mpi[@]/2/1}" "$exe" "${rargs[@]}" --out "$work/one"
    "$exe" "${rargs[@]}" --out "$work/plain"
    # routes_seen counts, under islands, the routes gathered from the islands, not an archive's size.
    diff <(refined "$work/plain" | grep -v routes_seen) <(refined "$work/one" | grep -v routes_seen) ||
      fail "one rank's refinement differs from a plain start's"
    # A plain start refines other starts than 2 islands (not island 1's routes, another searched
    # pace), so in general its J may differ; here the winner is the layout-paced keep_left, which no
    # search changes, and the J must then be the plain start's to the last digit.
    J=$(block "$work/spread" refinement | sed -n 's/^  refined_J: //p')
    grep -q "{route: keep_left, .* verified_J: $J," "$work/spread/summary.yaml" || fail "the winner is not keep_left"
    diff <(grep refined_J "$work/plain/summary.yaml") <(grep refined_J "$work/spread/summary.yaml") ||
      fail "the refined J of 2 ranks differs from a plain start's"
    ;;
  refine_sigterm)
    # T = 3 s: a rank stops at its solve's next IPOPT iteration, then the batch's results meet and
    # rank 0 writes, which on a loaded machine took up to 1.2 s past the ranks' SIGTERM.
    T=3
    [[ -n ${OCP_GROUP_SANITIZED:-} ]] && T=10
    # Eight robots: screening solves of seconds, so the signal finds both ranks in one.
    loud=(--method direct "$(dirname "$0")/../data/eight_robot_circle.yaml" --generations 8 --threads 1 --seed 1)
    "${mpi[@]}" --mca odls_base_sigkill_timeout $T "$exe" "${loud[@]}" --out "$work/out" \
      </dev/null >"$work/stdout" 2>"$work/stderr" &
    pid=$!
    for ((i = 0; i < 3000; ++i)); do
      grep -q 'refinement: screened 1/' "$work/stderr" 2>/dev/null && break
      kill -0 $pid 2>/dev/null || break
      sleep 0.1
    done
    terminate_and_wait 1200
    ((rc == 1)) || fail "mpirun's exit code $rc, not 1"
    [[ -n ${OCP_GROUP_SANITIZED:-} ]] ||
      awk -v t="$took" -v k="$T" 'BEGIN { exit !(t < 1.9 * k) }' || fail "the ranks ended only at mpirun's SIGKILL"
    grep -q '^signal: SIGTERM stopped the refinement' "$work/out/summary.yaml" || fail "no signal: in summary.yaml"
    # Where the signal lands (screening or the finalists) depends on the machine's speed; either way
    # the refinement is the stage cut.
    grep -q '^interrupted_stage: refinement' "$work/out/summary.yaml" || fail "the refinement was not interrupted"
    in_block "$work/out" refinement '^  ranks: 2' || fail "not 2 refining ranks"
    ;;
  refine_task_throws)
    rargs=(--method direct "$(dirname "$0")/../data/paper_two_robots.yaml" --generations 8 --threads 1 --seed 5)
    [[ -n $faults ]] || fail "no fault driver given"
    "${mpi[@]}" "$faults" throw-rank 1 "${rargs[@]}" --out "$work/out" </dev/null >"$work/stdout" 2>"$work/stderr"
    grep -v generation "$work/stderr"
    grep -q 'failed (task 1 threw on rank 1 (test fault))' "$work/stderr" || fail "no failed task said"
    grep -q 'screen_status: failed' "$work/out/summary.yaml" || fail "no failed screening in summary.yaml"
    grep -q 'screen_status: optimal' "$work/out/summary.yaml" || fail "rank 0's screenings are lost"
    in_block "$work/out" refinement '^  adopted: true' || fail "rank 0's finalist is not adopted"
    ;;
  refused_without_mpi)
    set +e
    "${mpi[@]}" "$exe" "${args[@]}" --out "$work/out" </dev/null 2>"$work/stderr"
    rc=$?
    set -e
    cat "$work/stderr"
    ((rc == 1)) || fail "exit code $rc, not 1"
    grep -q 'built without MPI' "$work/stderr" || fail "no message saying the build has no MPI"
    [[ ! -e "$work/out" ]] || fail "an output directory was written"
    ;;
  *) fail "unknown scenario" ;;
esac
echo "check_mpi $scenario: ok"
