#pragma once
// The processes of one command: a plain start is rank 0 of 1; under mpirun every rank runs the
// command, rank 0 alone prints and writes. Also the command's exit codes and its ways out.
#include <memory>
#include <optional>

#if OCP_GROUP_WITH_MPI
#include "ocp_group/search/mpi_session.hpp"
#endif

namespace ocp_group::app {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitRuntimeError = 2;
constexpr int kExitSignalBase = 128;  // + the signal's number, as a shell reports a signal

struct Ranks {
  int rank = 0, size = 1;
#if OCP_GROUP_WITH_MPI
  std::unique_ptr<mpi::Session> session;  // null for a plain start: it never touches MPI
#endif
  bool root() const { return rank == 0; }
};

// Opens the MPI session when mpirun started this process (built without MPI: refuses mpirun with
// more than one process, rank 0 saying why). Returns the exit code when the command must end now.
std::optional<int> start_ranks(Ranks& ranks, int* argc, char*** argv);

// Every way out after the work began. Under mpirun the ranks first agree whether any of them had a
// signal; if one had, every rank ends without MPI_Finalize: mpirun, signalled itself (SIGINT,
// SIGTERM), passes SIGTERM on to the ranks and no longer answers their MPI_Finalize, which would
// hold every rank until mpirun's SIGKILL. Rank 0 has written the output by then.
int finish(const Ranks& ranks, int code);

// The exit code of work that ended without an error: 128 + the signal's number after a signal.
int exit_code_after_signal();

// After an exception on one rank of several: ends every rank at once (with `what` said on stderr),
// so that none waits for this one. Returns (does nothing) for a plain start.
void end_all_ranks_on_error(const Ranks& ranks, const char* what);

}  // namespace ocp_group::app
