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
// state; a robot's later states are path_state at its path point (headings along the travel), or
// its target state once it has arrived. Row i's controls carry each robot from sample i to sample
// i + 1 (the last row repeats the last step's).
Trajectory trajectory_along_paths(const Group& group, double t_f, int samples, const GroupPaths& paths);

}  // namespace ocp_group
