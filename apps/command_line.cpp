#include "command_line.hpp"

#include <filesystem>
#include <system_error>

#include "ocp_group/problem/problem.hpp"
#include "ocp_group/version.hpp"

namespace ocp_group::app {

std::string default_problem() {
  const std::filesystem::path relative = "data/paper_two_robots.yaml";
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  for (const std::filesystem::path& candidate :
       {relative, exe.parent_path() / "../share/ocp_group/paper_two_robots.yaml",
        std::filesystem::path(OCP_GROUP_SOURCE_DIR) / relative})
    if (std::filesystem::exists(candidate)) return candidate.lexically_normal().string();
  return relative.string();  // not found: loading reports it
}

namespace {

// The options of the search and of the run as a whole.
void define_search_options(CLI::App& app, CommandLine& l) {
  app.add_option("--method", l.method_name, "pmp (indirect) or direct")->check(CLI::IsMember(enum_names<Method>()));
  app.add_option("problem", l.problem_path, "problem file (YAML, docs/problem-format.md); default: the paper's problem")
      ->capture_default_str();
  app.add_option("--runs", l.runs, "independent runs (seeds S, S+1, ...); each in DIR/run-NN")->check(CLI::Range(1, 100000));
  app.add_option("--seed", l.seed_text, "seed of the first run, 0 to 2^63 - 1 (default: the file's optimizer.seed)");
  app.add_option("--threads", l.threads, "worker threads (0: all hardware threads)")->check(CLI::Range(0, 1024));
  app.add_option("--out", l.out_dir, "output directory")->capture_default_str();
  app.add_option("--generations", l.generations, "generations (overrides the file)")->check(CLI::NonNegativeNumber);
  app.add_option("--max-evaluations", l.max_evaluations_text, "evaluation budget (0: none)");
  app.add_option("--restart-generations", l.restart_generations,
                 "redraw all but the best after this many generations without improvement (0: off, the paper's SOMA)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--integrator", l.integrator_name, "search integrator")->check(CLI::IsMember(enum_names<IntegratorKind>()));
  app.add_option("--objective", l.objective_name, "time: minimise t_f + F; terminal: minimise F")
      ->check(CLI::IsMember(enum_names<ObjectiveKind>()));
  app.add_option("--evaluate", l.evaluate_text, "evaluate this search vector q1,q2,... instead of searching");
}

// The options of the refinement, the extremal and the verification.
void define_refinement_options(CLI::App& app, CommandLine& l) {
  app.add_option("--refine", l.refine_name, "nlp: converge the search's best routes by IPOPT (default); none: the paper's pure search")
      ->check(CLI::IsMember({"nlp", "none"}));
  app.add_option("--constraints", l.constraints_name,
                 "refinement objective: soft (the paper's penalised J, default) or hard (min t_f with phi <= 0, chi <= 0)")
      ->check(CLI::IsMember(enum_names<ConstraintMode>()));
  app.add_option("--extremal", l.extremal_name,
                 "PMP extremal by indirect shooting after the refinement: auto (for --method pmp), always, never")
      ->check(CLI::IsMember(enum_names<ExtremalUse>()));
  app.add_option("--margin", l.margin_text, "hard constraints: extra clearance beyond the radii and d, in [0, 1000]");
  app.add_option("--clearance-tolerance", l.clearance_tolerance,
                 "verification: relative cut of a radius or of d still accepted (default: the file's constraint_tolerance, 0.05)")
      ->check(CLI::Range(0.0, 0.999999));
  app.add_option("--intervals", l.intervals, "refinement: multiple-shooting intervals N")->check(CLI::Range(2, 5000));
  app.add_option("--screen-intervals", l.screen_intervals,
                 "refinement: intervals of the coarse grid every start is screened on (0: automatic, N: no screening)")
      ->check(CLI::Range(0, 5000));
  app.add_option("--starts", l.starts, "refinement: distinct routes refined")->check(CLI::Range(1, 64));
  app.add_option("--processes", l.processes,
                 "refinement: worker processes for the NLP solves (default: one per thread; 1: none)")
      ->check(CLI::Range(1, 256));
}

// The flags and the MPI modes.
void define_mode_options(CLI::App& app, CommandLine& l) {
  app.add_flag("--quiet", l.quiet, "no progress output");
  app.add_flag("--check", l.check,
               "validate the problem file and the options, print the resolved settings and the problem's sizes, "
               "write nothing (exit 0: valid, 1: refused)");
  app.add_option("--mpi", l.mpi_split,
                 "under mpirun: islands (every run one island model over the ranks, the islands: section) or "
                 "runs (the --runs spread over the ranks, each run on one rank)")
      ->check(CLI::IsMember({"islands", "runs"}))
      ->capture_default_str();
  app.add_option("--mpi-refine", l.mpi_refine,
                 "under mpirun --mpi islands: spread (the refinement's NLP solves spread over the ranks) or rank0 "
                 "(rank 0 refines alone); the result is the same")
      ->check(CLI::IsMember({"spread", "rank0"}))
      ->capture_default_str();
}

}  // namespace

void define_options(CLI::App& app, CommandLine& line) {
  app.set_version_flag("--version", std::string("ocp_group ") + kVersion);
  line.problem_path = default_problem();
  define_search_options(app, line);
  define_refinement_options(app, line);
  define_mode_options(app, line);
}

}  // namespace ocp_group::app
