#pragma once
// How far a trajectory breaks the phase constraints of SPEC §1: the deepest cut into an obstacle
// and the closest approach of two robots, each with who, where and when, so that a status can say
// exactly what is violated.
#include <limits>
#include <string>

#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/problem/group.hpp"

namespace ocp_group {

struct ConstraintExcursion {
  bool found = false;  // false: no obstacle (or no pair) to check
  // Relative to the constraint's size: penetration / r_i for an obstacle, (d − distance) / d for a
  // pair (0 when d = 0). Negative: the constraint holds with room to spare.
  double relative = -std::numeric_limits<double>::infinity();
  double value = 0.0;  // the obstacle clearance (negative inside) or the distance of the pair
  double t = 0.0;
  int robot = -1;
  int other = -1;  // the obstacle's index, or the other robot's
  double x = 0.0, y = 0.0;  // position of `robot` at t
};

struct ConstraintCheck {
  ConstraintExcursion obstacle;  // the worst (largest relative) obstacle excursion
  ConstraintExcursion robots;    // the worst pair excursion
  double tolerance = 0.0;        // the allowed relative excursion (Problem::constraint_tolerance)
  double absolute = 0.0;         // an excursion up to this length is allowed too (hard mode's 1e-5)
  double d = 0.0;                // the robots' distance d

  bool obstacle_violated() const {
    return obstacle.found && obstacle.relative > tolerance && -obstacle.value > absolute;
  }
  bool robots_violated() const { return robots.found && robots.relative > tolerance && d - robots.value > absolute; }
  bool violated() const { return obstacle_violated() || robots_violated(); }
  // What is violated, by how much, where and when, e.g.
  //   robots r1 and r3 pass 0.00 apart at t = 0.50 s, d = 1.5 (tolerance 5% of d)
  std::string describe(const Group& group) const;
};

// Over every row of `trajectory` (rows [t, x, ...], as the evaluators and the verification record).
ConstraintCheck check_constraints(const Group& group, const Trajectory& trajectory, double tolerance);

}  // namespace ocp_group
