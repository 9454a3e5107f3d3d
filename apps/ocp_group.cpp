// ocp_group: optimal controls for a group of robots by the indirect (PMP) or the direct method,
// searched by the modified SOMA. See README.md for the options and exit codes, apps/command.hpp
// for the command's parts.
#include "command.hpp"

int main(int argc, char** argv) { return ocp_group::app::run_command(argc, argv); }
