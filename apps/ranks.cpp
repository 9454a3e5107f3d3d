#include "ranks.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "signals.hpp"

namespace ocp_group::app {

std::optional<int> start_ranks(Ranks& ranks, int* argc, char*** argv) {
#if OCP_GROUP_WITH_MPI
  try {
    if (mpi::launched_by_mpirun()) ranks.session = std::make_unique<mpi::Session>(argc, argv);
  } catch (const std::exception& e) {
    fmt::print(stderr, "ocp_group: error: {}\n", e.what());
    return kExitRuntimeError;
  }
  if (ranks.session) {
    ranks.rank = ranks.session->rank();
    ranks.size = ranks.session->size();
  }
#else
  (void)ranks, (void)argc, (void)argv;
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
  return std::nullopt;
}

int finish(const Ranks& ranks, int code) {
#if OCP_GROUP_WITH_MPI
  if (ranks.session) {
    int signo = 0;
    try {
      signo = ranks.session->maximum(caught_signal());
    } catch (const std::exception& e) {
      fmt::print(stderr, "ocp_group: rank {} of {}: error: {}; ending all ranks\n", ranks.rank, ranks.size, e.what());
      std::fflush(stderr);
      ranks.session->abort(kExitRuntimeError);
    }
    if (signo) ranks.session->leave_without_finalize(code != kExitOk ? code : kExitSignalBase + signo);
  }
#else
  (void)ranks;
#endif
  return code;
}

int exit_code_after_signal() { return caught_signal() ? kExitSignalBase + caught_signal() : kExitOk; }

void end_all_ranks_on_error(const Ranks& ranks, const char* what) {
#if OCP_GROUP_WITH_MPI
  if (ranks.size > 1) {
    fmt::print(stderr, "ocp_group: rank {} of {}: error: {}; ending all ranks\n", ranks.rank, ranks.size, what);
    std::fflush(stderr);
    ranks.session->abort(kExitRuntimeError);
  }
#else
  (void)ranks, (void)what;
#endif
}

}  // namespace ocp_group::app
