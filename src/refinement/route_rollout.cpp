#include "ocp_group/refinement/route_rollout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <numbers>

#include "ocp_group/problem/time_scale.hpp"

namespace ocp_group {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

PlanarPoint position_of(const Robot& r, const Eigen::VectorXd& x) {
  return {x[r.model->position_x_index()], x[r.model->position_y_index()]};
}

// sqrt, not hypot: the rollout's distances are far from overflow, and hypot was most of its time.
double distance2(PlanarPoint a, PlanarPoint b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }
double distance(PlanarPoint a, PlanarPoint b) { return std::sqrt(distance2(a, b)); }

// (x, y) turned counter-clockwise by `angle`.
PlanarPoint rotated(double x, double y, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * x - s * y, s * x + c * y};
}

// The turns a yielding robot tries (cos, sin): both ways round, 30° apart, its dodge side first
// (positive angles are mirrored for a robot that dodges right), up to going back the way it came.
constexpr double kCos30 = 0.86602540378443865, kSin30 = 0.5;
constexpr PlanarPoint kTurns[] = {{kCos30, kSin30}, {kCos30, -kSin30}, {kSin30, kCos30}, {kSin30, -kCos30},
                                  {0.0, 1.0},       {0.0, -1.0},       {-kSin30, kCos30}, {-kSin30, -kCos30},
                                  {-kCos30, kSin30}, {-kCos30, -kSin30}, {-1.0, 0.0}};

}  // namespace

int route_key_count(const Group& g) {
  const int R = g.robot_count(), O = static_cast<int>(g.obstacles().size());
  return R * (3 + O);
}

RouteChoices route_choices(const Group& g, std::span<const double> keys) {
  const int R = g.robot_count(), O = static_cast<int>(g.obstacles().size());
  RouteChoices c;
  c.order.resize(R);
  std::iota(c.order.begin(), c.order.end(), 0);
  std::stable_sort(c.order.begin(), c.order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
  c.side.resize(static_cast<std::size_t>(R) * O);
  for (int k = 0; k < R * O; ++k) c.side[k] = keys[R + k] < 0.5 ? 1 : -1;
  c.pace.resize(R);
  c.dodge.resize(R);
  for (int j = 0; j < R; ++j) {
    c.pace[j] = 0.5 + 0.5 * std::clamp(keys[R + R * O + j], 0.0, 1.0);
    c.dodge[j] = keys[2 * R + R * O + j] < 0.5 ? 1 : -1;
  }
  return c;
}

std::vector<double> uniform_route_keys(const Group& g, bool left, bool reversed) {
  const int R = g.robot_count(), O = static_cast<int>(g.obstacles().size());
  std::vector<double> keys(route_key_count(g), left ? 0.25 : 0.75);
  for (int j = 0; j < R; ++j) {
    keys[j] = (reversed ? R - j : j + 1) / (R + 1.0);
    keys[R + R * O + j] = 1.0;  // full pace
  }
  return keys;
}

PlanarPoint RolloutPlan::at(int j, int step) const {
  const std::vector<PlanarPoint>& p = positions[j];
  return p[std::min<std::size_t>(step, p.size() - 1)];
}

RouteRollout::RouteRollout(const Group& g) : group_(g) {
  const int R = g.robot_count();
  const auto& obstacles = g.obstacles();
  double longest = 0.0;
  for (int j = 0; j < R; ++j) {
    start_.push_back(position_of(g.robot(j), g.robot(j).initial));
    target_.push_back(position_of(g.robot(j), g.robot(j).target));
    longest = std::max(longest, distance(start_[j], target_[j]));
  }
  const double scale = g.min_distance() > 0.0 ? g.min_distance() : std::max(longest, 1.0) / 8.0;
  // The margin the robots keep beyond r_i and d: room for the NLP's smoothing of the corners.
  const double margin = 0.1 * scale;
  pair_distance_ = g.min_distance() + margin;
  double fastest = 0.0, slowest_time = 0.0;
  for (int j = 0; j < R; ++j) {
    const double t = robot_travel_time(g.robot(j)), D = distance(start_[j], target_[j]);
    speed_.push_back(t > 0.0 ? D / t : 0.0);
    fastest = std::max(fastest, speed_.back());
    slowest_time = std::max(slowest_time, t);
  }
  // A robot that need not move still has to get out of the way: at the group's top speed.
  if (fastest <= 0.0) fastest = 1.0;
  for (double& v : speed_)
    if (v <= 0.0) v = fastest;
  // Steering circles: inflated by the margin, but never over the robot's own start or target.
  for (int j = 0; j < R; ++j)
    for (const CircularObstacle& o : obstacles) {
      const double room = std::min(distance(start_[j], {o.x, o.y}), distance(target_[j], {o.x, o.y})) - o.radius;
      inflated_.push_back(o.radius + std::clamp(0.5 * room, 0.0, margin));
    }
  // Steps of an eighth of d at the top speed: pairs are checked at every step, so the step must be
  // small beside d; three straight-run times bound the waiting and the detours.
  const double step = std::min(scale / 8.0, std::max(longest, scale) / 40.0);
  dt_ = step / fastest;
  max_steps_ = static_cast<int>(std::ceil(3.0 * std::max(slowest_time, step / fastest) / dt_)) + 16;
}

// Where robot j heads from p, ignoring the other robots: straight at its target unless an
// (inflated) obstacle blocks the way, then along the tangent to that circle on the chosen side; a
// tangent blocked by another obstacle gives way to that one's tangent. Zero at the target.
RouteRollout::Heading RouteRollout::navigation(int j, PlanarPoint p, const RouteChoices& choices) const {
  const auto& obstacles = group_.obstacles();
  const int O = static_cast<int>(obstacles.size());
  const double gx = target_[j].x - p.x, gy = target_[j].y - p.y, L = std::sqrt(gx * gx + gy * gy);
  if (L < 1e-12) return {};
  Heading h{gx / L, gy / L};
  double reach = L;
  // The obstacles steered round so far (the first 64), so that two tangents cannot send it to and fro.
  std::uint64_t steered = 0;
  for (int pass = 0; pass < O; ++pass) {
    int blocking = -1;
    double nearest = kInfinity;
    for (int o = 0; o < O; ++o) {
      const double R = inflated_[j * O + o], cx = obstacles[o].x - p.x, cy = obstacles[o].y - p.y;
      const double along = cx * h.x + cy * h.y, across2 = cx * cx + cy * cy - along * along;
      if (along <= 0.0 || across2 >= R * R || along - std::sqrt(R * R - across2) > reach) continue;
      if (along < nearest) {
        nearest = along;
        blocking = o;
      }
    }
    const std::uint64_t bit = blocking >= 0 && blocking < 64 ? std::uint64_t{1} << blocking : 0;
    if (blocking < 0 || (steered & bit)) break;
    steered |= bit;
    const double R = inflated_[j * O + blocking], cx = obstacles[blocking].x - p.x, cy = obstacles[blocking].y - p.y;
    const double D = std::sqrt(cx * cx + cy * cy), side = choices.side[j * O + blocking];
    if (D > R) {
      const PlanarPoint t = rotated(cx / D, cy / D, side * std::asin(R / D));
      h = {t.x, t.y};
      reach = std::sqrt(D * D - R * R);
    } else {
      // Inside the steering circle: along it, pushed out towards its rim.
      const PlanarPoint t = rotated(cx / D, cy / D, side * 0.5 * std::numbers::pi);
      const double push = std::min(1.0, (R - D) / std::max(R - obstacles[blocking].radius, 1e-12));
      const double hx = t.x - push * cx / D, hy = t.y - push * cy / D, n = std::sqrt(hx * hx + hy * hy);
      h = {hx / n, hy / n};
      reach = 0.0;
    }
  }
  return h;
}

// The least room a robot has at p at the step: to the obstacles' edges, and to the `others` (robots
// planned before it) beyond d plus the margin. Negative: p is not allowed.
double RouteRollout::clearance(PlanarPoint p, int step, const std::vector<int>& others, const RolloutPlan& plan) const {
  double room = kInfinity;
  for (const CircularObstacle& o : group_.obstacles()) room = std::min(room, distance(p, {o.x, o.y}) - o.radius);
  for (int q : others) room = std::min(room, distance(p, plan.at(q, step)) - pair_distance_);
  return room;
}

// The last step at which a robot planned before comes within reach of `target` (−1: never; the
// step limit: one parks there), so that a robot that has arrived knows until when it may be asked
// to step aside.
int RouteRollout::last_visit(const RolloutPlan& plan, const std::vector<int>& planned, PlanarPoint target) const {
  int last = -1;
  for (int q : planned) {
    const std::vector<PlanarPoint>& path = plan.positions[q];
    if (distance(path.back(), target) < pair_distance_) return max_steps_;
    for (int i = static_cast<int>(path.size()) - 1; i > last; --i)
      if (distance(path[i], target) < pair_distance_) {
        last = i;
        break;
      }
  }
  return last;
}

// Robot j's positions, step by step, given the robots planned before it: on along its heading at
// its pace where that keeps clear of them and of the obstacles; else it yields, staying or stepping
// aside at full speed, whichever keeps clear and makes most headway (if none keeps clear, the one
// that keeps the most room). Once at its target it stays there, stepping aside while a robot
// planned before it passes, and stops recording when none will come by again.
void RouteRollout::plan_robot(int j, const RouteChoices& choices, const std::vector<int>& planned,
                              RolloutPlan& plan) const {
  const PlanarPoint goal = target_[j];
  const double travel = speed_[j] * choices.pace[j] * dt_, full = speed_[j] * dt_;
  const int free_after = last_visit(plan, planned, goal);
  std::vector<PlanarPoint>& path = plan.positions[j];
  path.assign(1, start_[j]);
  PlanarPoint p = start_[j];
  Heading facing = distance(p, goal) > 0.0 ? Heading{goal.x - p.x, goal.y - p.y} : Heading{1.0, 0.0};
  int arrived = distance(p, goal) == 0.0 ? 0 : -1;
  const double reach = pair_distance_ + 1.01 * std::max(full, travel);
  std::vector<int> near;
  near.reserve(planned.size());
  for (int i = 0; i < max_steps_; ++i) {
    if (arrived >= 0 && i > free_after) break;
    const Heading h = navigation(j, p, choices);
    if (h.x != 0.0 || h.y != 0.0) facing = h;
    // Only the robots within a step of d can be reached this step: the others need no check.
    near.clear();
    for (int q : planned)
      if (distance2(p, plan.at(q, i + 1)) < reach * reach) near.push_back(q);
    // On as planned where that keeps clear: onto the target when within reach, else along the heading.
    const double to_goal = distance(p, goal);
    PlanarPoint best = to_goal <= travel ? goal : PlanarPoint{p.x + travel * h.x, p.y + travel * h.y};
    double best_room = clearance(best, i + 1, near, plan);
    if (best_room < 0.0) {
      // Yield: stay, or step aside at full speed, whichever keeps clear and makes most headway.
      best = p;
      best_room = clearance(p, i + 1, near, plan);
      double best_headway = 0.0;
      const double fn = std::sqrt(facing.x * facing.x + facing.y * facing.y), fx = facing.x / fn, fy = facing.y / fn;
      for (const PlanarPoint& turn : kTurns) {
        const double dx = fx * turn.x - choices.dodge[j] * fy * turn.y, dy = choices.dodge[j] * fx * turn.y + fy * turn.x;
        const PlanarPoint c{p.x + full * dx, p.y + full * dy};
        const double room = clearance(c, i + 1, near, plan), headway = dx * h.x + dy * h.y;
        const bool better = room >= 0.0 ? best_room < 0.0 || headway > best_headway : room > best_room;
        if (!better) continue;
        best = c;
        best_room = room;
        best_headway = headway;
      }
    }
    p = best;
    path.push_back(p);
    if (p.x == goal.x && p.y == goal.y) {
      if (arrived < 0) arrived = i + 1;
    } else {
      arrived = -1;
    }
  }
  plan.arrival[j] = (arrived >= 0 ? arrived : static_cast<int>(path.size()) - 1) * dt_;
  if (arrived < 0) plan.unfinished += distance(p, goal);
}

// The plan's worst obstacle penetration and pair intrusion, over every step, and its makespan.
void RouteRollout::measure(RolloutPlan& plan) const {
  const int R = group_.robot_count();
  std::size_t steps = 0;
  for (const auto& path : plan.positions) steps = std::max(steps, path.size());
  double obstacle_room = kInfinity, pair_room = kInfinity;
  for (int j = 0; j < R; ++j)
    for (const PlanarPoint& p : plan.positions[j])
      for (const CircularObstacle& o : group_.obstacles())
        obstacle_room = std::min(obstacle_room, distance(p, {o.x, o.y}) - o.radius);
  for (std::size_t i = 0; i < steps; ++i)
    for (const auto& [a, b] : group_.pairs())
      pair_room = std::min(pair_room, distance(plan.at(a, static_cast<int>(i)), plan.at(b, static_cast<int>(i))));
  plan.obstacle_violation = std::max(0.0, -obstacle_room);
  plan.pair_violation = R >= 2 ? std::max(0.0, group_.min_distance() - pair_room) : 0.0;
  plan.makespan = plan.arrival.empty() ? 0.0 : *std::max_element(plan.arrival.begin(), plan.arrival.end());
}

RolloutPlan RouteRollout::run(const RouteChoices& choices) const {
  const int R = group_.robot_count();
  RolloutPlan plan;
  plan.dt = dt_;
  plan.positions.resize(R);
  plan.arrival.assign(R, 0.0);
  std::vector<int> planned;
  planned.reserve(R);
  for (int j : choices.order) {
    plan_robot(j, choices, planned, plan);
    planned.push_back(j);
  }
  measure(plan);
  return plan;
}

}  // namespace ocp_group
