#pragma once
// The ocp_group command as a function: what main() runs, and what a test driver runs with faults
// injected into the MPI island model (tests/mpi_faults_main.cpp). See README.md for the options
// and exit codes.
#include "ocp_group/search/island_faults.hpp"

namespace ocp_group::app {

// Runs the command on `argv` (under mpirun, on every rank) and returns its exit code.
int run_command(int argc, char** argv, const IslandFaults& faults = {});

}  // namespace ocp_group::app
