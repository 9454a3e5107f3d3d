#pragma once
// ocp_group --check: the problem and options validated, the resolved settings and the problem's
// sizes printed, nothing written.
#include <string>

#include "ocp_group/problem/problem.hpp"

namespace ocp_group::app {

// Prints, as YAML on stdout, the problem's sizes for `method` (robots, pairs, obstacles, the search
// dimension, the refinement's NLP variables and constraints on the full and the screening grid) and
// the resolved settings in problem-file form (every default filled in), after checking `out_dir` as a
// run would (OutputDirectory::check_target, creating nothing). Returns the exit code: 0, or 1 for an
// unusable output directory or sizes that cannot be computed (the message on stderr).
int print_check(const Problem& problem, Method method, const std::string& out_dir, int runs);

}  // namespace ocp_group::app
