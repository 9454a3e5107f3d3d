// ocp_group: optimal controls for a group of robots by the indirect (PMP) or the direct method,
// searched by the modified SOMA. See README.md for the options and exit codes.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <sstream>

#include "ocp_group/output.hpp"
#include "ocp_group/problem_loader.hpp"
#include "ocp_group/solve.hpp"
#include "ocp_group/version.hpp"
#include "progress.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitRuntimeError = 2;
constexpr int kExitInterrupted = 130;

std::atomic<bool> g_interrupted{false};

extern "C" void on_sigint(int) {
  g_interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the program at once
}

std::vector<double> parse_vector(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      throw std::invalid_argument("--evaluate: '" + item + "' is not a number");
    }
    if (item.find_first_not_of(" \t", used) != std::string::npos)
      throw std::invalid_argument("--evaluate: '" + item + "' is not a number");
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument("--evaluate: the vector is empty");
  return out;
}

// The bundled default problem: in the working directory, beside an installed binary, or in the
// source tree this binary was built from.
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

}  // namespace

int main(int argc, char** argv) {
  using namespace ocp_group;
  CLI::App app{"ocp_group: minimum-time controls for a group of robots (indirect PMP or direct method, modified SOMA)"};
  app.set_version_flag("--version", std::string("ocp_group ") + kVersion);
  std::string method_name = "pmp", problem_path = default_problem(), out_dir = "out";
  std::string integrator_name, objective_name, evaluate_text, refine_name, constraints_name;
  int intervals = -1, starts = -1;
  double margin = -1.0;
  int runs = 1, threads = -1, generations = -1, restart_generations = -1;
  long long seed = -1, max_evaluations = -1;
  bool quiet = false;
  app.add_option("--method", method_name, "pmp (indirect) or direct")->check(CLI::IsMember({"pmp", "direct"}));
  app.add_option("problem", problem_path, "problem file (YAML, docs/problem-format.md); default: the paper's problem")
      ->capture_default_str();
  app.add_option("--runs", runs, "independent runs (seeds S, S+1, ...); each in DIR/run-NN")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "seed of the first run (default: the file's optimizer.seed)")->check(CLI::NonNegativeNumber);
  app.add_option("--threads", threads, "worker threads (0: all hardware threads)")->check(CLI::Range(0, 1024));
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.add_option("--generations", generations, "generations (overrides the file)")->check(CLI::NonNegativeNumber);
  app.add_option("--max-evaluations", max_evaluations, "evaluation budget (0: none)")->check(CLI::NonNegativeNumber);
  app.add_option("--restart-generations", restart_generations,
                 "redraw all but the best after this many generations without improvement (0: off, the paper's SOMA)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--integrator", integrator_name, "search integrator")->check(CLI::IsMember({"cvode", "rk4"}));
  app.add_option("--objective", objective_name, "time: minimise t_f + F; terminal: minimise F")
      ->check(CLI::IsMember({"time", "terminal"}));
  app.add_option("--evaluate", evaluate_text, "evaluate this search vector q1,q2,... instead of searching");
  app.add_option("--refine", refine_name, "nlp: converge the search's best routes by IPOPT (default); none: the paper's pure search")
      ->check(CLI::IsMember({"nlp", "none"}));
  app.add_option("--constraints", constraints_name,
                 "refinement objective: soft (the paper's penalised J, default) or hard (min t_f with phi <= 0, chi <= 0)")
      ->check(CLI::IsMember({"soft", "hard"}));
  app.add_option("--margin", margin, "hard constraints: extra clearance beyond the radii and d")->check(CLI::Range(0.0, 1e3));
  app.add_option("--intervals", intervals, "refinement: multiple-shooting intervals N")->check(CLI::Range(2, 5000));
  app.add_option("--starts", starts, "refinement: distinct routes refined")->check(CLI::Range(1, 64));
  app.add_flag("--quiet", quiet, "no progress output");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  // Everything is checked before anything is written.
  Problem problem;
  std::vector<double> given;
  const Method method = method_name == "pmp" ? Method::kPmp : Method::kDirect;
  try {
    problem = load_problem(problem_path);
    if (seed >= 0) problem.optimizer.seed = static_cast<std::uint64_t>(seed);
    if (threads >= 0) problem.optimizer.threads = threads;
    if (max_evaluations >= 0) problem.optimizer.max_evaluations = max_evaluations;
    if (restart_generations >= 0) problem.optimizer.restart_generations = restart_generations;
    if (generations >= 0) {  // an explicit budget is the search's, with or without refinement
      (method == Method::kPmp ? problem.pmp.generations : problem.direct.generations) = generations;
      problem.refine.search_generations = 0;
    }
    if (!integrator_name.empty())
      problem.integrator.kind = integrator_name == "cvode" ? IntegratorKind::kCvode : IntegratorKind::kRk4;
    if (!objective_name.empty())
      problem.cost.objective = objective_name == "time" ? ObjectiveKind::kTime : ObjectiveKind::kTerminal;
    if (!refine_name.empty()) problem.refine.enabled = refine_name == "nlp";
    if (!constraints_name.empty())
      problem.refine.transcription.mode = constraints_name == "hard" ? ConstraintMode::kHard : ConstraintMode::kSoft;
    if (margin >= 0.0) problem.refine.transcription.margin = margin;
    if (intervals > 0) problem.refine.transcription.intervals = intervals;
    if (starts > 0) problem.refine.starts = starts;
    std::string why;
    if (!problem.optimizer.IsValid(&why)) throw std::invalid_argument("optimizer settings: " + why);
    if (!problem.refine.IsValid(&why)) throw std::invalid_argument("refinement settings: " + why);
    if (!evaluate_text.empty()) {
      given = parse_vector(evaluate_text);
      const auto evaluator = make_evaluator(problem, method);
      if (static_cast<int>(given.size()) != evaluator->dimension())
        throw std::invalid_argument(fmt::format("--evaluate: the {} vector of this problem has {} components, got {}",
                                                to_string(method), evaluator->dimension(), given.size()));
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "ocp_group: error: {}\n", e.what());
    return kExitBadInput;
  }

  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  std::signal(SIGINT, on_sigint);
  try {
    if (!given.empty()) {
      const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(given.data(), static_cast<Eigen::Index>(given.size()));
      const Solution s = evaluate_vector(problem, method, q);
      write_run(out_dir, problem, s, {problem.optimizer.seed, 1, command_line});
      fmt::print("{}", s.FullReport());
      return kExitOk;
    }
    std::vector<SeriesEntry> series;
    const int generations_planned = method == Method::kPmp ? problem.pmp.generations : problem.direct.generations;
    const std::uint64_t first_seed = problem.optimizer.seed;
    for (int r = 0; r < runs && !g_interrupted.load(); ++r) {
      Problem run_problem = problem;
      run_problem.optimizer.seed = first_seed + static_cast<std::uint64_t>(r);
      const std::string dir = runs > 1 ? fmt::format("{}/run-{:02d}", out_dir, r + 1) : out_dir;
      app::ProgressReporter progress(quiet, generations_planned,
                                     runs > 1 ? fmt::format("run {}/{}", r + 1, runs) : std::string(to_string(method)));
      const Solution s = solve(
          run_problem, method,
          [&](const GenerationRecord& rec, const Eigen::VectorXd&) {
            progress.update(rec);
            return !g_interrupted.load();
          },
          &g_interrupted);
      progress.finish();
      write_run(dir, run_problem, s, {run_problem.optimizer.seed, s.search.threads, command_line});
      fmt::print("{}{}", runs > 1 ? fmt::format("[{}] ", dir) : "", quiet ? s.BriefReport() + "\n" : s.FullReport());
      series.push_back({dir, run_problem.optimizer.seed, s});
    }
    if (runs > 1 && !series.empty())
      write_file_atomically(std::filesystem::path(out_dir) / "series.yaml", series_yaml(method, series));
    if (g_interrupted.load()) {
      fmt::print(stderr, "ocp_group: interrupted; the best result so far is written to {}\n", out_dir);
      return kExitInterrupted;
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "ocp_group: error: {}\n", e.what());
    return kExitRuntimeError;
  }
  return kExitOk;
}
