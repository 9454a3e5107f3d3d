#pragma once
// Planar paths of a group's robots turned into a trajectory the refinement can start from: states
// through the models' path_state, controls through a least-squares fit of each sample step. The
// geometric starts (geometric_starts.hpp) and the route rollouts (route_rollout.hpp) share it.
#include <functional>

#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/problem/group.hpp"

namespace ocp_group {

// Where a robot's path is at one time: its position, its planar velocity, and whether it has
// arrived (then the robot's target state stands in for the path, exactly).
struct PathPoint {
  double x = 0.0, y = 0.0;
  double vx = 0.0, vy = 0.0;
  bool at_target = false;
};

// The path of robot j at the fraction s ∈ (0, 1] of the trajectory's duration.
using GroupPaths = std::function<PathPoint(int j, double s)>;

// Rows [t, x (n), u (m)] at samples + 1 equally spaced times over [0, t_f]: row 0 is the initial
// state; a robot's later states are path_state at its path point (headings along the travel,
// continued from the sample before), or its target state once it has arrived. With ease_share > 0
// the states that are not the position (a heading, a velocity) are eased from the initial state's
// over the first ease_share of the samples and to the target's over as many before the arrival,
// so that no sample step asks for a turn the controls cannot make (a robot facing away from its
// path, a target heading across it); the positions stay on the path. Row i's controls carry each
// robot from sample i to sample i + 1 (the last row repeats the last step's).
Trajectory trajectory_along_paths(const Group& group, double t_f, int samples, const GroupPaths& paths,
                                  double ease_share);

// The starts' ease_share: 0.35 from 8 robots on, 0 below. The eased guesses lead to other basins:
// from 8 robots on, on every layout of the benchmark set, as good or better (the eight-robot circle
// J 2.2403 → 2.1528, a 16-robot field 4.3532 → 4.0767); below, not always (the paper's problem
// in hard mode t_f 1.77942 → 1.78640). docs/performance.md, "Eased path guesses".
inline double default_path_ease(int robots) { return robots >= 8 ? 0.35 : 0.0; }

}  // namespace ocp_group
