#pragma once
// Faults a test injects into the MPI island model (mpi_islands.hpp, mpi_tasks.hpp): hooks the
// library calls at fixed points and a test driver sets; empty, they do nothing. Declared without
// MPI, so a program can hand them on whether or not it is built with OCP_GROUP_MPI.
#include <functional>

namespace ocp_group {

struct IslandFaults {
  // Called on every rank after each generation of the search, before the ranks agree whether to
  // stop: a test's crashed rank leaves the process from here.
  std::function<void(int rank, int ranks, int generation)> after_generation;
  // Called on a refinement task's rank before the task runs: what it throws is that task's failure
  // on every rank, as the task's own exception would be.
  std::function<void(int task, int rank)> before_task;
};

}  // namespace ocp_group
