#pragma once
// A cheap, collision-aware rollout of a group in the plane, driven by route choices: who goes first,
// which side of each obstacle each robot takes, how fast it travels and which way it steps aside.
// Robots are planned one at a time in priority order (prioritized planning): each moves as a point
// at its model's travel speed round the obstacles on its chosen sides, and yields to the robots
// planned before it. The result is a collision-free (where the choices allow) planar plan that the
// refinement can start from (rollout_starts.hpp), instead of straight lines through the obstacles.
#include <span>
#include <vector>

#include "ocp_group/problem/group.hpp"

namespace ocp_group {

// The choices one rollout makes. Sides are +1 (pass the obstacle on the robot's left: it veers
// left, the obstacle on its right) or −1 (right); the pace scales the robot's travel speed (its
// evasive steps keep the full speed, so that a slow robot can still get out of the way).
struct RouteChoices {
  std::vector<int> order;          // robots, first planned first
  std::vector<signed char> side;   // side[j·O + o] for robot j and obstacle o
  std::vector<double> pace;        // in [0.5, 1]
  std::vector<signed char> dodge;  // +1: a yielding robot tries its left first, −1 its right
};

// The number of route keys of a group: a priority key per robot, a side key per robot and obstacle,
// a pace key and a dodge key per robot, each in [0, 1].
int route_key_count(const Group& group);

// The choices the keys give: the robots sorted by their priority keys (ties by index); a side or
// dodge key below 0.5 is left, else right; pace = 0.5 + key / 2.
RouteChoices route_choices(const Group& group, std::span<const double> keys);

// The keys of uniform choices: every robot on the same side of every obstacle and dodging that way,
// at full pace, planned in index order or in reverse.
std::vector<double> uniform_route_keys(const Group& group, bool left, bool reversed);

struct PlanarPoint {
  double x = 0.0, y = 0.0;
};

// What a rollout gives: every robot's position at the steps 0, dt, 2·dt, … (a robot that has
// arrived for good stops recording: its last position is its target from then on), and its quality.
struct RolloutPlan {
  double dt = 0.0;
  std::vector<std::vector<PlanarPoint>> positions;  // [robot][step]
  std::vector<double> arrival;  // when each robot reached its target for good (the last step otherwise)
  double makespan = 0.0;        // the latest arrival
  double obstacle_violation = 0.0;  // the deepest penetration of an obstacle (0: clear)
  double pair_violation = 0.0;      // how far the closest pair came inside d (0: never)
  double unfinished = 0.0;          // Σ distance to target of robots that did not arrive in time

  PlanarPoint at(int j, int step) const;
  bool collision_free() const { return obstacle_violation == 0.0 && pair_violation == 0.0 && unfinished == 0.0; }
};

// The rollout of one group; what depends on the layout alone (speeds, time step, inflated radii) is
// worked out once. run() is const and allocates only its plan, so several threads may share one.
class RouteRollout {
 public:
  explicit RouteRollout(const Group& group);
  RolloutPlan run(const RouteChoices& choices) const;
  const Group& group() const { return group_; }
  double dt() const { return dt_; }

 private:
  struct Heading {
    double x = 0.0, y = 0.0;
  };
  Heading navigation(int j, PlanarPoint p, const RouteChoices& choices) const;
  void plan_robot(int j, const RouteChoices& choices, const std::vector<int>& planned, RolloutPlan& plan) const;
  int last_visit(const RolloutPlan& plan, const std::vector<int>& planned, PlanarPoint target) const;
  double clearance(PlanarPoint p, int step, const std::vector<int>& others, const RolloutPlan& plan) const;
  void measure(RolloutPlan& plan) const;

  const Group& group_;
  std::vector<PlanarPoint> start_, target_;
  std::vector<double> speed_;     // travel distance per unit time
  std::vector<double> inflated_;  // [j·O + o]: the radius robot j steers round obstacle o at
  double dt_ = 0.0;
  double pair_distance_ = 0.0;    // d plus a margin: what a yielding robot keeps from the others
  int max_steps_ = 0;
};

}  // namespace ocp_group
