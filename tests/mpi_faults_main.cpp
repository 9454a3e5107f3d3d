// ocp_group_mpi_faults: the ocp_group command (apps/command.hpp) with one fault injected into the
// MPI island model through the library's hooks (search/island_faults.hpp), for tests/check_mpi.sh:
//   ocp_group_mpi_faults exit-rank R:G ARGS...  rank R leaves after generation G (exit code 3,
//                                               without MPI_Finalize), as a crashed rank would
//   ocp_group_mpi_faults throw-rank R ARGS...   every refinement task on rank R throws
// ARGS are the command's own.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "command.hpp"

namespace {

int usage() {
  std::fprintf(stderr, "usage: ocp_group_mpi_faults exit-rank RANK:GENERATION | throw-rank RANK  ARGS...\n");
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string fault = argv[1], where = argv[2];
  ocp_group::IslandFaults faults;
  int rank = -1, generation = -1;
  if (fault == "exit-rank" && std::sscanf(where.c_str(), "%d:%d", &rank, &generation) == 2) {
    faults.after_generation = [rank, generation](int me, int ranks, int g) {
      if (me != rank || g != generation) return;
      std::fprintf(stderr, "ocp_group: rank %d of %d: leaving after generation %d without MPI_Finalize (test fault)\n",
                   me, ranks, g);
      std::fflush(stderr);
      std::_Exit(3);
    };
  } else if (fault == "throw-rank" && std::sscanf(where.c_str(), "%d", &rank) == 1) {
    faults.before_task = [rank](int task, int me) {
      if (me == rank)
        throw std::runtime_error("task " + std::to_string(task) + " threw on rank " + std::to_string(me) + " (test fault)");
    };
  } else {
    return usage();
  }
  argv[2] = argv[0];  // the command's own arguments follow, under the driver's name
  return ocp_group::app::run_command(argc - 2, argv + 2, faults);
}
