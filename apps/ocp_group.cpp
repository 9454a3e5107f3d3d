// ocp_group: optimal controls for a group of robots by the indirect (PMP) or the direct method,
// searched by the modified SOMA. See README.md for the options and exit codes.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <csignal>
#include <sys/resource.h>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "ocp_group/output/output.hpp"
#include "ocp_group/output/output_directory.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/problem/run_overrides.hpp"
#include "ocp_group/solve.hpp"
#include "ocp_group/support/work_limits.hpp"
#include "ocp_group/version.hpp"
#include "check.hpp"
#include "progress.hpp"
#if OCP_GROUP_WITH_MPI
#include "ocp_group/search/mpi_islands.hpp"
#include "ocp_group/search/mpi_session.hpp"
#endif

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitRuntimeError = 2;
constexpr int kExitSignalBase = 128;  // + the signal's number, as a shell reports a signal

// The first of SIGINT, SIGTERM, SIGHUP stops the search; the best so far is still written whole.
std::atomic<int> g_signal{0};

extern "C" void on_signal(int signo) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signo);
  std::signal(signo, SIG_DFL);  // the same signal again ends the program at once
}

const char* signal_name(int signo) {
  switch (signo) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
  }
  return "signal";
}

// A whole integer in [lo, hi], or an error naming the option: never cut to size.
long long parse_integer(const char* option, const std::string& text, long long lo, long long hi) {
  long long v = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
    throw std::invalid_argument(fmt::format("{}: must be an integer in [{}, {}], got '{}'", option, lo, hi, text));
  return v;
}

// A finite number in [lo, hi], written whole (no trailing text, no nan or inf), or an error naming the option.
double parse_real(const char* option, const std::string& text, double lo, double hi) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v < lo || v > hi)
    throw std::invalid_argument(fmt::format("{}: must be a finite number in [{}, {}], got '{}'", option, lo, hi, text));
  return v;
}

// The status line of a result that is not solved, on stderr as well, so it is not missed in a log.
void warn_unless_solved(const ocp_group::Solution& s, const std::string& dir) {
  if (s.status == ocp_group::SolutionStatus::kConstraintsViolated)
    fmt::print(stderr, "ocp_group: {}: {}: {}\n", dir, to_string(s.status), s.message);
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
  if (out.empty()) throw std::invalid_argument("--evaluate: the vector is empty; give q1,q2,... or leave the option out");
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

// One run of a series spread over MPI ranks, as its rank made it, for rank 0 to write.
struct RenderedRun {
  int index = 0;  // 0-based run number
  ocp_group::RunFiles files;
  ocp_group::SeriesRow row;
  std::string report, warning;
  bool interrupted = false;
  std::string stage;  // the stage that was cut, when interrupted
};

#if OCP_GROUP_WITH_MPI
std::string pack(const std::vector<RenderedRun>& runs) {
  ocp_group::mpi::ByteWriter w;
  w.put<std::int64_t>(static_cast<std::int64_t>(runs.size()));
  for (const RenderedRun& r : runs) {
    w.put<int>(r.index).put<bool>(r.files.searched).put_string(r.files.trajectory).put_string(r.files.log);
    w.put_string(r.files.summary).put_string(r.row.directory).put<std::uint64_t>(r.row.seed).put_string(r.row.status);
    w.put<double>(r.row.J).put<double>(r.row.t_f).put<double>(r.row.verified_J).put<double>(r.row.wall_seconds);
    w.put_string(r.report).put_string(r.warning).put<bool>(r.interrupted).put_string(r.stage);
  }
  return w.bytes();
}

std::vector<RenderedRun> unpack(const std::string& bytes) {
  ocp_group::mpi::ByteReader in(bytes);
  std::vector<RenderedRun> runs(static_cast<std::size_t>(in.get<std::int64_t>()));
  for (RenderedRun& r : runs) {
    r.index = in.get<int>();
    r.files.searched = in.get<bool>();
    r.files.trajectory = in.get_string();
    r.files.log = in.get_string();
    r.files.summary = in.get_string();
    r.row.directory = in.get_string();
    r.row.seed = in.get<std::uint64_t>();
    r.row.status = in.get_string();
    r.row.J = in.get<double>();
    r.row.t_f = in.get<double>();
    r.row.verified_J = in.get<double>();
    r.row.wall_seconds = in.get<double>();
    r.report = in.get_string();
    r.warning = in.get_string();
    r.interrupted = in.get<bool>();
    r.stage = in.get_string();
  }
  return runs;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  using namespace ocp_group;
  // Under mpirun every rank runs this program: rank 0 alone prints and writes. A plain start never
  // touches MPI.
  int rank = 0, ranks = 1;
#if OCP_GROUP_WITH_MPI
  std::unique_ptr<mpi::Session> session;
  try {
    if (mpi::launched_by_mpirun()) session = std::make_unique<mpi::Session>(&argc, &argv);
  } catch (const std::exception& e) {
    fmt::print(stderr, "ocp_group: error: {}\n", e.what());
    return kExitRuntimeError;
  }
  if (session) {
    rank = session->rank();
    ranks = session->size();
  }
#else
  // Built without MPI (OCP_GROUP_MPI=OFF), every rank of `mpirun -np P` would do the whole work alone
  // and write the same output: refused, before any work, by every rank (rank 0 says why).
  for (const char* size_name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* size = std::getenv(size_name); size && std::atoi(size) > 1) {
      const char* r = std::getenv(size_name[0] == 'O' ? "OMPI_COMM_WORLD_RANK" : "PMI_RANK");
      if (!r || std::string(r) == "0")
        fmt::print(stderr, "ocp_group: error: started by mpirun with {} processes, but this ocp_group is built "
                   "without MPI (OCP_GROUP_MPI=OFF); run it alone, or build with MPI\n", size);
      return kExitBadInput;
    }
#endif
  const bool root = rank == 0;
  CLI::App app{"ocp_group: minimum-time controls for a group of robots (indirect PMP or direct method, modified SOMA)"};
  app.set_version_flag("--version", std::string("ocp_group ") + kVersion);
  std::string method_name = "pmp", problem_path = default_problem(), out_dir = "out";
  std::string integrator_name, objective_name, evaluate_text, refine_name, constraints_name, extremal_name;
  std::string seed_text, max_evaluations_text;
  int intervals = -1, starts = -1, screen_intervals = -1;
  std::string margin_text;
  double clearance_tolerance = -1.0;
  int runs = 1, threads = -1, generations = -1, restart_generations = -1, processes = -1;
  bool quiet = false, check = false;
  std::string mpi_split = "islands", mpi_refine = "spread";
  app.add_option("--method", method_name, "pmp (indirect) or direct")->check(CLI::IsMember(enum_names<Method>()));
  app.add_option("problem", problem_path, "problem file (YAML, docs/problem-format.md); default: the paper's problem")
      ->capture_default_str();
  app.add_option("--runs", runs, "independent runs (seeds S, S+1, ...); each in DIR/run-NN")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed_text, "seed of the first run, 0 to 2^63 - 1 (default: the file's optimizer.seed)");
  app.add_option("--threads", threads, "worker threads (0: all hardware threads)")->check(CLI::Range(0, 1024));
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.add_option("--generations", generations, "generations (overrides the file)")->check(CLI::NonNegativeNumber);
  app.add_option("--max-evaluations", max_evaluations_text, "evaluation budget (0: none)");
  app.add_option("--restart-generations", restart_generations,
                 "redraw all but the best after this many generations without improvement (0: off, the paper's SOMA)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--integrator", integrator_name, "search integrator")->check(CLI::IsMember(enum_names<IntegratorKind>()));
  app.add_option("--objective", objective_name, "time: minimise t_f + F; terminal: minimise F")
      ->check(CLI::IsMember(enum_names<ObjectiveKind>()));
  app.add_option("--evaluate", evaluate_text, "evaluate this search vector q1,q2,... instead of searching");
  app.add_option("--refine", refine_name, "nlp: converge the search's best routes by IPOPT (default); none: the paper's pure search")
      ->check(CLI::IsMember({"nlp", "none"}));
  app.add_option("--constraints", constraints_name,
                 "refinement objective: soft (the paper's penalised J, default) or hard (min t_f with phi <= 0, chi <= 0)")
      ->check(CLI::IsMember(enum_names<ConstraintMode>()));
  app.add_option("--extremal", extremal_name,
                 "PMP extremal by indirect shooting after the refinement: auto (for --method pmp), always, never")
      ->check(CLI::IsMember(enum_names<ExtremalUse>()));
  app.add_option("--margin", margin_text, "hard constraints: extra clearance beyond the radii and d, in [0, 1000]");
  app.add_option("--clearance-tolerance", clearance_tolerance,
                 "verification: relative cut of a radius or of d still accepted (default: the file's constraint_tolerance, 0.05)")
      ->check(CLI::Range(0.0, 0.999999));
  app.add_option("--intervals", intervals, "refinement: multiple-shooting intervals N")->check(CLI::Range(2, 5000));
  app.add_option("--screen-intervals", screen_intervals,
                 "refinement: intervals of the coarse grid every start is screened on (0: automatic, N: no screening)")
      ->check(CLI::Range(0, 5000));
  app.add_option("--starts", starts, "refinement: distinct routes refined")->check(CLI::Range(1, 64));
  app.add_option("--processes", processes,
                 "refinement: worker processes for the NLP solves (default: one per thread; 1: none)")
      ->check(CLI::Range(1, 256));
  app.add_flag("--quiet", quiet, "no progress output");
  app.add_flag("--check", check,
               "validate the problem file and the options, print the resolved settings and the problem's sizes, "
               "write nothing (exit 0: valid, 1: refused)");
  app.add_option("--mpi", mpi_split,
                 "under mpirun: islands (every run one island model over the ranks, the islands: section) or "
                 "runs (the --runs spread over the ranks, each run on one rank)")
      ->check(CLI::IsMember({"islands", "runs"}))
      ->capture_default_str();
  app.add_option("--mpi-refine", mpi_refine,
                 "under mpirun --mpi islands: spread (the refinement's NLP solves spread over the ranks) or rank0 "
                 "(rank 0 refines alone); the result is the same")
      ->check(CLI::IsMember({"spread", "rank0"}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Every rank has the same command line: one message is enough.
    const int code = root ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 1);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  if (ranks > 1) quiet = quiet || !root;

  // Everything is checked before anything is written.
  Problem problem;
  std::vector<double> given;
  const Method method = parse_method(method_name);
  const bool evaluating = app.count("--evaluate") > 0;  // an empty vector is an error, not a search
  try {
    problem = load_problem(problem_path);
    constexpr long long kMax = std::numeric_limits<long long>::max();
    RunOverrides o;
    if (!seed_text.empty()) o.seed = static_cast<std::uint64_t>(parse_integer("--seed", seed_text, 0, kMax));
    const std::uint64_t first_seed = o.seed.value_or(problem.optimizer.seed);
    if (runs > 1 && first_seed > static_cast<std::uint64_t>(kMax) - static_cast<std::uint64_t>(runs - 1))
      throw std::invalid_argument(fmt::format("--seed: the seeds of {} runs must stay below 2^63", runs));
    if (!max_evaluations_text.empty()) o.max_evaluations = parse_integer("--max-evaluations", max_evaluations_text, 0, kMax);
    if (threads >= 0) o.threads = threads;
    if (restart_generations >= 0) o.restart_generations = restart_generations;
    if (generations >= 0) o.generations = generations;
    if (!integrator_name.empty()) o.integrator = integrator_name;
    if (!objective_name.empty()) o.objective = objective_name;
    if (!refine_name.empty()) o.refine = refine_name;
    if (!constraints_name.empty()) o.constraints = constraints_name;
    if (app.count("--margin")) o.margin = parse_real("--margin", margin_text, 0.0, 1e3);
    if (!extremal_name.empty()) o.extremal = extremal_name;
    if (intervals > 0) o.intervals = intervals;
    if (starts > 0) o.starts = starts;
    if (screen_intervals >= 0) o.screen_intervals = screen_intervals;
    if (processes > 0) o.processes = processes;
    if (clearance_tolerance >= 0.0) o.clearance_tolerance = clearance_tolerance;
    apply_overrides(problem, method, o);  // checked by the same rules as the file
    // IPOPT's solves use the cores as processes (one per thread unless --processes says); not under
    // MPI, whose ranks must not fork.
    if (processes <= 0) problem.refine.processes = ranks > 1 ? 1 : problem.optimizer.resolved_threads();
    if (evaluating) {
      given = parse_vector(evaluate_text);
      const auto evaluator = make_evaluator(problem, method);
      if (std::string why; !evaluator->IsAdmissible(given, &why)) throw std::invalid_argument("--evaluate: " + why);
    }
  } catch (const std::exception& e) {
    if (root) fmt::print(stderr, "ocp_group: error: {}\n", e.what());  // every rank read the same input
    return kExitBadInput;
  }
  if (check) return root ? app::print_check(problem, method, out_dir, runs) : kExitOk;  // nothing written

  // An address-space limit too small for the linear solver's buffers would hang or crash it later.
  if (struct rlimit as{}; ::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY &&
                          static_cast<long long>(as.rlim_cur) < limits::kMinAddressSpaceBytes) {
    if (root)
      fmt::print(stderr, "ocp_group: error: out of memory: the address-space limit (ulimit -v) of {} MiB is below the "
                 "{} MiB this program needs\n", static_cast<long long>(as.rlim_cur) >> 20,
                 limits::kMinAddressSpaceBytes >> 20);
    return kExitRuntimeError;
  }

  // The output directory is checked, and its staging directory made, before any work (by rank 0,
  // which tells the others whether to go on).
  std::unique_ptr<OutputDirectory> output;
  int ready = kExitOk;
  if (root) try {
      output = std::make_unique<OutputDirectory>(out_dir);
    } catch (const OutputDirectoryError& e) {
      fmt::print(stderr, "ocp_group: error: {}\n", e.what());
      ready = kExitBadInput;
    } catch (const std::exception& e) {
      fmt::print(stderr, "ocp_group: error: {}\n", e.what());
      ready = kExitRuntimeError;
    }
#if OCP_GROUP_WITH_MPI
  if (session) try {
      ready = session->broadcast(ready);
    } catch (const std::exception& e) {
      fmt::print(stderr, "ocp_group: error: {}\n", e.what());
      session->abort(kExitRuntimeError);
    }
#endif
  if (ready != kExitOk) return ready;
  const std::filesystem::path staging = root ? output->staging() : std::filesystem::path();

  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  for (int signo : {SIGINT, SIGTERM, SIGHUP}) std::signal(signo, on_signal);
  // A signal that did not stop a search (it came during verification or writing) is still told.
  // `stage`: the stage the signal cut ("" when every stage had finished).
  auto signal_info = [&](const std::string& stage) {
    const int signo = g_signal.load();
    if (signo == 0) return std::string();
    const std::string what = !stage.empty() ? "stopped the " + stage
                             : evaluating   ? std::string("arrived during the evaluation; the result is complete")
                                            : std::string("arrived after the search and every later stage had finished; the result is complete");
    return fmt::format("{} {}", signal_name(signo), what);
  };
  // Every way out after the work began. Under mpirun the ranks first agree whether any of them had a
  // signal; if one had, every rank ends without MPI_Finalize: mpirun, signalled itself (SIGINT,
  // SIGTERM), passes SIGTERM on to the ranks and no longer answers their MPI_Finalize, which would
  // hold every rank until mpirun's SIGKILL. Rank 0 has written the output by then.
  auto finish = [&](int code) {
#if OCP_GROUP_WITH_MPI
    if (session) {
      int signo = 0;
      try {
        signo = session->maximum(g_signal.load());
      } catch (const std::exception& e) {
        fmt::print(stderr, "ocp_group: rank {} of {}: error: {}; ending all ranks\n", rank, ranks, e.what());
        std::fflush(stderr);
        session->abort(kExitRuntimeError);
      }
      if (signo) session->leave_without_finalize(code != kExitOk ? code : kExitSignalBase + signo);
    }
#endif
    return code;
  };
  try {
    if (evaluating && !root) return finish(kExitOk);  // an evaluation is rank 0's alone
    if (evaluating) {
      const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(given.data(), static_cast<Eigen::Index>(given.size()));
      const Solution s = evaluate_vector(problem, method, q);
      write_run(staging, problem, s, {problem.optimizer.seed, 1, command_line, signal_info("")});
      output->publish();
      fmt::print("{}", s.FullReport());
      warn_unless_solved(s, out_dir);
      return finish(g_signal.load() ? kExitSignalBase + g_signal.load() : kExitOk);
    }
    // Which runs this rank does: all of them, or under `--mpi runs` every ranks-th from its own rank.
    const bool spread = ranks > 1 && mpi_split == "runs";
    std::vector<RenderedRun> done;
    // The generations that will run: with refinement the search stops at refine.search_generations.
    int generations_planned = method == Method::kPmp ? problem.pmp.generations : problem.direct.generations;
    if (problem.refine.enabled && problem.refine.search_generations > 0)
      generations_planned = std::min(generations_planned, problem.refine.search_generations);
    const std::uint64_t first_seed = problem.optimizer.seed;
    // Islands start every run together: whether a signal ends the series is agreed by all, or one
    // rank would wait in the next run's first generation for one that has stopped.
    auto series_stopped = [&] {
#if OCP_GROUP_WITH_MPI
      if (session && !spread) return session->maximum(g_signal.load()) != 0;
#endif
      return g_signal.load() != 0;
    };
    for (int r = spread ? rank : 0; r < runs && !series_stopped(); r += spread ? ranks : 1) {
      Problem run_problem = problem;
      run_problem.optimizer.seed = first_seed + static_cast<std::uint64_t>(r);
      const std::string name = runs > 1 ? fmt::format("run-{:02d}", r + 1) : std::string();
      const std::string dir = runs > 1 ? fmt::format("{}/{}", out_dir, name) : out_dir;
      app::ProgressReporter progress(quiet, generations_planned,
                                     runs > 1 ? fmt::format("run {}/{}", r + 1, runs) : std::string(to_string(method)));
      std::unique_ptr<IslandSearch> islands;
#if OCP_GROUP_WITH_MPI
      if (session && !spread)
        islands = std::make_unique<mpi::MpiIslands>(*session, run_problem.islands,
                                                    make_evaluator(run_problem, method)->search_space().dimension(),
                                                    mpi_refine == "spread");
#endif
      const Solution s = solve(
          run_problem, method,
          [&](const GenerationRecord& rec, const Eigen::VectorXd&) {
            progress.update(rec);
            return !g_signal.load();
          },
          [] { return g_signal.load() != 0; }, islands.get(),
          [&](const std::string& message) { progress.line("refinement", message); });
      progress.finish();
      if (islands && !root) continue;  // island 0 refines, reports and writes
      RenderedRun out;
      out.index = r;
      out.files = render_run(run_problem, s, {run_problem.optimizer.seed, s.search.threads, command_line,
                                              signal_info(s.interrupted ? s.interrupted_stage : std::string())});
      out.row = series_row({dir, run_problem.optimizer.seed, s});
      out.report = fmt::format("{}{}", runs > 1 ? fmt::format("[{}] ", dir) : "", quiet || !root ? s.BriefReport() + "\n" : s.FullReport());
      if (s.status == SolutionStatus::kConstraintsViolated)
        out.warning = fmt::format("ocp_group: {}: {}: {}\n", dir, to_string(s.status), s.message);
      out.interrupted = s.interrupted;
      out.stage = s.interrupted_stage;
      if (root) {  // written now; another rank's runs wait in `done` to be sent
        write_run_files(staging / name, out.files);
        out.files = {};
        fmt::print("{}", out.report);
        fmt::print(stderr, "{}", out.warning);
      }
      done.push_back(std::move(out));
    }
#if OCP_GROUP_WITH_MPI
    // A spread series: every rank's runs to rank 0, which writes them with its own.
    if (spread) {
      if (!root) {
        mpi::send_bytes(pack(done), 0, 3);
        done.clear();
      } else {
        for (int from = 1; from < ranks; ++from)
          for (RenderedRun& r : unpack(mpi::receive_bytes(from, 3))) {
            write_run_files(staging / (runs > 1 ? fmt::format("run-{:02d}", r.index + 1) : std::string()), r.files);
            r.files = {};
            fmt::print("{}", r.report);
            fmt::print(stderr, "{}", r.warning);
            done.push_back(std::move(r));
          }
        std::sort(done.begin(), done.end(), [](const RenderedRun& a, const RenderedRun& b) { return a.index < b.index; });
      }
    }
#endif
    if (!root) return finish(g_signal.load() ? kExitSignalBase + g_signal.load() : kExitOk);
    std::vector<SeriesRow> series;
    for (const RenderedRun& r : done) series.push_back(r.row);
    if (runs > 1 && !series.empty()) write_file_atomically(staging / "series.yaml", series_yaml(method, series));
    output->publish();
    if (const int signo = g_signal.load()) {
      const bool stopped = !done.empty() && done.back().interrupted;
      fmt::print(stderr, "ocp_group: {}; {} written to {}\n", signal_info(stopped ? done.back().stage : std::string()),
                 stopped ? "the best result so far is" : "the results are", out_dir);
      return finish(kExitSignalBase + signo);
    }
  } catch (const std::bad_alloc&) {
    // Out of memory is a run-time failure with a message, never a crash.
    fmt::print(stderr, "ocp_group: error: out of memory; the problem's settings ask for more than this machine "
                       "gives (docs/problem-format.md, \"Limits\")\n");
    return kExitRuntimeError;
  } catch (const std::exception& e) {
#if OCP_GROUP_WITH_MPI
    // One rank's failure ends every rank at once, so that none waits for this one.
    if (ranks > 1) {
      fmt::print(stderr, "ocp_group: rank {} of {}: error: {}; ending all ranks\n", rank, ranks, e.what());
      std::fflush(stderr);
      session->abort(kExitRuntimeError);
    }
#endif
    fmt::print(stderr, "ocp_group: error: {}\n", e.what());
    return kExitRuntimeError;
  }
  return finish(kExitOk);
}
