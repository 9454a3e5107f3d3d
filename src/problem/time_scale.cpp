#include "ocp_group/problem/time_scale.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ocp_group {

namespace {

// Planar speed |(ẋ, ẏ)| of robot r at state x under the corners of its control box, the largest.
double corner_speed(const Robot& r, const Eigen::VectorXd& x) {
  const RobotModel& model = *r.model;
  const int m = model.control_size();
  std::vector<double> u(m), dx(model.state_size());
  double best = 0.0;
  for (int corner = 0; corner < (1 << m); ++corner) {
    for (int i = 0; i < m; ++i) u[i] = (corner >> i) & 1 ? r.control_upper[i] : r.control_lower[i];
    model.dynamics(x.data(), u.data(), dx.data());
    best = std::max(best, std::hypot(dx[model.position_x_index()], dx[model.position_y_index()]));
  }
  return best;
}

}  // namespace

double robot_travel_time(const Robot& r) {
  const RobotModel& model = *r.model;
  const double D = std::hypot(r.target[model.position_x_index()] - r.initial[model.position_x_index()],
                              r.target[model.position_y_index()] - r.initial[model.position_y_index()]);
  if (D <= 0.0 || model.control_size() > 16) return 0.0;
  const double v = corner_speed(r, r.initial);
  if (v > 1e-9) return D / v;
  // At rest: the speed reached after a short push under each corner gives the acceleration.
  const double h = 1e-3;
  double a = 0.0;
  const int m = model.control_size();
  std::vector<double> u(m);
  Eigen::VectorXd dx(model.state_size());
  for (int corner = 0; corner < (1 << m); ++corner) {
    for (int i = 0; i < m; ++i) u[i] = (corner >> i) & 1 ? r.control_upper[i] : r.control_lower[i];
    model.dynamics(r.initial.data(), u.data(), dx.data());
    const Eigen::VectorXd pushed = r.initial + h * dx;
    model.dynamics(pushed.data(), u.data(), dx.data());
    a = std::max(a, std::hypot(dx[model.position_x_index()], dx[model.position_y_index()]) / h);
  }
  return a > 1e-9 ? 2.0 * std::sqrt(D / a) : 0.0;
}

double layout_travel_time(const Group& g) {
  double longest = 0.0;
  for (const Robot& r : g.robots()) longest = std::max(longest, robot_travel_time(r));
  return longest > 0.0 ? longest : 1.0;
}

void apply_layout_time_scale(Problem& p) {
  const double T = layout_travel_time(p.group);
  p.direct.t_plus = 1.75 * T;
  p.direct.dt = p.direct.t_plus / 10.0;
  p.direct.shift_lower = -0.32 * p.direct.t_plus;
  p.direct.shift_upper = 0.32 * p.direct.t_plus;
  double lo = 0.0, hi = 0.0;
  for (const Robot& r : p.group.robots()) {
    for (int i = 0; i < r.control_lower.size(); ++i) {
      const double c = 0.5 * (r.control_lower[i] + r.control_upper[i]), w = r.control_upper[i] - r.control_lower[i];
      lo = std::min(lo, c - w);
      hi = std::max(hi, c + w);
    }
  }
  if (hi > lo) {
    p.direct.node_lower = lo;
    p.direct.node_upper = hi;
  }
  p.pmp.t_plus = 2.5 * T;
  p.pmp.shift_lower = -0.57 * p.pmp.t_plus;
  p.pmp.shift_upper = 0.29 * p.pmp.t_plus;
}

}  // namespace ocp_group
