#include "run.hpp"

#include <fmt/core.h>

#include <memory>

#include "ocp_group/solve.hpp"
#include "progress.hpp"
#include "signals.hpp"
#if OCP_GROUP_WITH_MPI
#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "ocp_group/search/mpi_islands.hpp"
#endif

namespace ocp_group::app {

namespace {

// The status line of a result that is not solved, on stderr as well, so it is not missed in a log.
void warn_unless_solved(const Solution& s, const std::string& dir) {
  if (s.status == SolutionStatus::kConstraintsViolated)
    fmt::print(stderr, "ocp_group: {}: {}: {}\n", dir, to_string(s.status), s.message);
}

// The island model of one run over every rank, or null for a run of its own.
std::unique_ptr<IslandSearch> make_islands(const Work& work, const Problem& problem, bool islands) {
#if OCP_GROUP_WITH_MPI
  if (work.ranks.session && islands)
    return std::make_unique<mpi::MpiIslands>(*work.ranks.session, problem.islands,
                                             make_evaluator(problem, work.settings.method)->search_space().dimension(),
                                             work.line.mpi_refine == "spread", work.faults);
#else
  (void)work, (void)problem, (void)islands;
#endif
  return nullptr;
}

}  // namespace

std::string run_name(int runs, int index) { return runs > 1 ? fmt::format("run-{:02d}", index + 1) : std::string(); }

int evaluate_given(const Work& work) {
  const Problem& problem = work.settings.problem;
  const std::vector<double>& given = work.settings.given;
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(given.data(), static_cast<Eigen::Index>(given.size()));
  const Solution s = evaluate_vector(problem, work.settings.method, q);
  write_run(work.staging, problem, s, {problem.optimizer.seed, 1, work.command_line, signal_info("", true)});
  work.output->publish();
  fmt::print("{}", s.FullReport());
  warn_unless_solved(s, work.line.out_dir);
  return finish(work.ranks, exit_code_after_signal());
}

bool run_one(const Work& work, int r, bool islands, int generations_planned, RenderedRun& out) {
  const CommandLine& line = work.line;
  const Method method = work.settings.method;
  const int runs = line.runs;
  Problem run_problem = work.settings.problem;
  run_problem.optimizer.seed = work.settings.problem.optimizer.seed + static_cast<std::uint64_t>(r);
  const std::string dir = runs > 1 ? fmt::format("{}/{}", line.out_dir, run_name(runs, r)) : line.out_dir;
  ProgressReporter progress(line.quiet, generations_planned,
                            runs > 1 ? fmt::format("run {}/{}", r + 1, runs) : std::string(to_string(method)));
  const std::unique_ptr<IslandSearch> island_search = make_islands(work, run_problem, islands);
  const Solution s = solve(
      run_problem, method,
      [&](const GenerationRecord& rec, const Eigen::VectorXd&) {
        progress.update(rec);
        return !caught_signal();
      },
      [] { return caught_signal() != 0; }, island_search.get(),
      [&](const std::string& message) { progress.line("refinement", message); });
  progress.finish();
  const bool root = work.ranks.root();
  if (island_search && !root) return false;  // island 0 refines, reports and writes
  out.index = r;
  out.files = render_run(run_problem, s, {run_problem.optimizer.seed, s.search.threads, work.command_line,
                                          signal_info(s.interrupted ? s.interrupted_stage : std::string(), false)});
  out.row = series_row({dir, run_problem.optimizer.seed, s});
  out.report = fmt::format("{}{}", runs > 1 ? fmt::format("[{}] ", dir) : "",
                           line.quiet || !root ? s.BriefReport() + "\n" : s.FullReport());
  if (s.status == SolutionStatus::kConstraintsViolated)
    out.warning = fmt::format("ocp_group: {}: {}: {}\n", dir, to_string(s.status), s.message);
  out.interrupted = s.interrupted;
  out.stage = s.interrupted_stage;
  return true;
}

void write_rendered(const Work& work, RenderedRun& run) {
  write_run_files(work.staging / run_name(work.line.runs, run.index), run.files);
  run.files = {};
  fmt::print("{}", run.report);
  fmt::print(stderr, "{}", run.warning);
}

}  // namespace ocp_group::app
