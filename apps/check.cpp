#include "check.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <exception>
#include <sstream>

#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "ocp_group/output/output.hpp"
#include "ocp_group/output/output_directory.hpp"
#include "ocp_group/refinement/refinement_stage.hpp"
#include "ocp_group/refinement/transcription.hpp"

namespace ocp_group::app {

namespace {

std::string grid_sizes(const Problem& problem, int intervals) {
  TranscriptionSettings settings = problem.refine.transcription;
  settings.intervals = intervals;
  const ShootingTranscription t(problem, settings);
  return fmt::format("{{intervals: {}, variables: {}, constraints: {}, inequalities: {}}}", intervals,
                     t.variable_count(), t.constraint_count(), t.inequality_count());
}

}  // namespace

int print_check(const Problem& problem, Method method, const std::string& out_dir, int runs) {
  std::string text;
  try {
    OutputDirectory::check_target(out_dir);  // as a run checks it, without making its staging directory
    const Group& g = problem.group;
    const int dimension = make_evaluator(problem, method)->search_space().dimension();
    const int full = problem.refine.transcription.intervals;
    const int screen = screening_intervals(problem, problem.refine);
    std::ostringstream o;
    o << "check: ok\n";
    o << fmt::format("problem: {}\n", problem.source.empty() ? std::string("(unnamed)") : problem.source);
    o << fmt::format("method: {}\n", to_string(method));
    o << fmt::format("output: {}  # usable; not written by --check\n", out_dir);
    o << fmt::format("runs: {}\nthreads: {}  # resolved from optimizer.threads\n", runs,
                     problem.optimizer.resolved_threads());
    o << fmt::format("processes: {}  # the refinement's worker processes (--processes)\n", problem.refine.processes);
    o << "sizes:\n";
    o << fmt::format("  robots: {}\n  pairs: {}\n  obstacles: {}\n", g.robot_count(), g.pairs().size(),
                     g.obstacles().size());
    o << fmt::format("  search_dimension: {}\n", dimension);
    o << fmt::format("  refinement: {}\n", problem.refine.enabled ? "nlp" : "none  # the sizes below are not used");
    o << fmt::format("  constraints: {}\n", to_string(problem.refine.transcription.mode));
    o << fmt::format("  nlp_full_grid: {}\n", grid_sizes(problem, full));
    o << fmt::format("  nlp_screening_grid: {}{}\n", grid_sizes(problem, screen),
                     screen < full ? "" : "  # no screening: the full grid");
    o << "settings:\n";
    std::istringstream settings(problem_yaml(problem));
    for (std::string line; std::getline(settings, line);) o << "  " << line << "\n";
    text = o.str();
  } catch (const std::exception& e) {
    fmt::print(stderr, "ocp_group: error: {}\n", e.what());
    return 1;
  }
  fmt::print("{}", text);
  return 0;
}

}  // namespace ocp_group::app
