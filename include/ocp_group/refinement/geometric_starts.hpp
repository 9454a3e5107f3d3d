#pragma once
// Starts for the refinement that need no search: drawn from the layout alone, for any number of
// robots (refinement_stage.hpp screens and converges them beside the search's route classes).
#include <string>
#include <vector>

#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

// Where a refinement starts: a trajectory (rows [t, x, u, …]) and where it came from.
struct StartGuess {
  std::string route;          // the route class, or the name of a geometric start
  double search_value = 0.0;  // the search's objective for it (NaN for a geometric start)
  Trajectory trajectory;
};

// Geometric starts that need no search: every robot on the straight line from its initial to its
// target position, over the time t_f, bent aside by half the robots' distance d mid-way, all to
// their left ("keep left") or all to their right ("keep right"): the two ways a group can pass
// through itself without a collision, for any number of robots. States come from the models'
// path_state (headings along the travel), controls from a least-squares fit of each sample step.
// With `priorities`, a group also gets one start per robot ("priority_<name>"): that robot drives
// straight through in 2/3 of t_f and holds at its target, the others keep left behind it — who
// yields, which the two uniform patterns leave to the NLP.
std::vector<StartGuess> straight_line_candidates(const Problem& problem, double t_f, bool priorities = false);

}  // namespace ocp_group
