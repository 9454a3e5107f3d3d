#pragma once
// The ocp_group command as a function: what main() runs. See README.md for the options and exit
// codes.
namespace ocp_group::app {

// Runs the command on `argv` (under mpirun, on every rank) and returns its exit code.
int run_command(int argc, char** argv);

}  // namespace ocp_group::app
