#include "command.hpp"

#include <fmt/core.h>
#include <sys/resource.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <new>

#include "check.hpp"
#include "command_line.hpp"
#include "ocp_group/support/work_limits.hpp"
#include "ranks.hpp"
#include "run.hpp"
#include "series.hpp"
#include "settings.hpp"
#include "signals.hpp"

namespace ocp_group::app {

namespace {

// An address-space limit too small for the linear solver's buffers would hang or crash it later:
// false, said by rank 0, when it is.
bool address_space_suffices(bool root) {
  if (struct rlimit as{}; ::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY &&
                          static_cast<long long>(as.rlim_cur) < limits::kMinAddressSpaceBytes) {
    if (root)
      fmt::print(stderr, "ocp_group: error: out of memory: the address-space limit (ulimit -v) of {} MiB is below the "
                 "{} MiB this program needs\n", static_cast<long long>(as.rlim_cur) >> 20,
                 limits::kMinAddressSpaceBytes >> 20);
    return false;
  }
  return true;
}

// The output directory is checked, and its staging directory made, before any work (by rank 0,
// which tells the others whether to go on). Returns the exit code: kExitOk to go on.
int prepare_output(const Ranks& ranks, const std::string& out_dir, std::unique_ptr<OutputDirectory>& output) {
  int ready = kExitOk;
  if (ranks.root()) try {
      output = std::make_unique<OutputDirectory>(out_dir);
    } catch (const OutputDirectoryError& e) {
      fmt::print(stderr, "ocp_group: error: {}\n", e.what());
      ready = kExitBadInput;
    } catch (const std::exception& e) {
      fmt::print(stderr, "ocp_group: error: {}\n", e.what());
      ready = kExitRuntimeError;
    }
#if OCP_GROUP_WITH_MPI
  if (ranks.session) try {
      ready = ranks.session->broadcast(ready);
    } catch (const std::exception& e) {
      fmt::print(stderr, "ocp_group: error: {}\n", e.what());
      ranks.session->abort(kExitRuntimeError);
    }
#endif
  return ready;
}

// The work once everything is checked: an evaluation (rank 0's alone) or a series of runs. Every
// failure is a run-time error with a message, never a crash.
int run_work(const Work& work) {
  try {
    if (work.line.evaluating) return work.ranks.root() ? evaluate_given(work) : finish(work.ranks, kExitOk);
    return run_series(work);
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "ocp_group: error: out of memory; the problem's settings ask for more than this machine "
                       "gives (docs/problem-format.md, \"Limits\")\n");
    return kExitRuntimeError;
  } catch (const std::exception& e) {
    end_all_ranks_on_error(work.ranks, e.what());  // one rank's failure ends every rank at once
    fmt::print(stderr, "ocp_group: error: {}\n", e.what());
    return kExitRuntimeError;
  }
}

std::string joined(int argc, char** argv) {
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  return command_line;
}

}  // namespace

int run_command(int argc, char** argv, const IslandFaults& faults) {
  Ranks ranks;
  if (const std::optional<int> refused = start_ranks(ranks, &argc, &argv)) return *refused;
  const bool root = ranks.root();
  CLI::App app{"ocp_group: minimum-time controls for a group of robots (indirect PMP or direct method, modified SOMA)"};
  CommandLine line;
  define_options(app, line);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Every rank has the same command line: one message is enough.
    const int code = root ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 1);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  line.evaluating = app.count("--evaluate") > 0;
  line.margin_given = app.count("--margin") > 0;
  if (ranks.size > 1) line.quiet = line.quiet || !root;
  // Everything is checked before anything is written.
  Settings settings;
  try {
    settings = resolve_settings(line, ranks.size);
  } catch (const std::exception& e) {
    if (root) fmt::print(stderr, "ocp_group: error: {}\n", e.what());  // every rank read the same input
    return kExitBadInput;
  }
  if (line.check) return root ? print_check(settings.problem, settings.method, line.out_dir, line.runs) : kExitOk;
  if (!address_space_suffices(root)) return kExitRuntimeError;
  std::unique_ptr<OutputDirectory> output;
  if (const int ready = prepare_output(ranks, line.out_dir, output); ready != kExitOk) return ready;
  const std::filesystem::path staging = root ? output->staging() : std::filesystem::path();
  const std::string command_line = joined(argc, argv);
  install_signal_handlers();
  return run_work({ranks, line, settings, output.get(), staging, command_line, faults});
}

}  // namespace ocp_group::app
