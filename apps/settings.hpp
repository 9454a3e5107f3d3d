#pragma once
// The run's settings: the problem file with the command line's overrides, checked whole before
// anything is written.
#include <vector>

#include "command_line.hpp"
#include "ocp_group/problem/problem.hpp"

namespace ocp_group::app {

struct Settings {
  Problem problem;
  Method method = Method::kPmp;
  std::vector<double> given;  // the --evaluate vector, when evaluating
};

// Loads the problem file, applies the options (checked by the same rules as the file) and, for
// --evaluate, parses the vector and checks it is admissible. `ranks`: the MPI ranks (1 for a
// plain start), under which the refinement never forks worker processes. A bad input throws (a
// std::exception whose message names the option or the file).
Settings resolve_settings(const CommandLine& line, int ranks);

}  // namespace ocp_group::app
