#include "ocp_group/evaluation/constraint_check.hpp"

#include <fmt/core.h>

#include <cmath>

namespace ocp_group {

ConstraintCheck check_constraints(const Group& g, const Trajectory& trajectory, double tolerance) {
  ConstraintCheck c;
  c.tolerance = tolerance;
  const double d = g.min_distance();
  c.d = d;
  auto position = [&](const double* x, int j) {
    const Robot& r = g.robot(j);
    return std::pair{x[g.state_offset(j) + r.model->position_x_index()], x[g.state_offset(j) + r.model->position_y_index()]};
  };
  for (const auto& row : trajectory.rows) {
    const double t = row[0];
    const double* x = row.data() + 1;
    for (int j = 0; j < g.robot_count(); ++j) {
      const auto [px, py] = position(x, j);
      for (std::size_t i = 0; i < g.obstacles().size(); ++i) {
        const CircularObstacle& o = g.obstacles()[i];
        const double clearance = std::hypot(px - o.x, py - o.y) - o.radius;
        const double relative = -clearance / o.radius;
        if (!c.obstacle.found || relative > c.obstacle.relative)
          c.obstacle = {true, relative, clearance, t, j, static_cast<int>(i), px, py};
      }
      for (int k = j + 1; k < g.robot_count(); ++k) {
        const auto [qx, qy] = position(x, k);
        const double distance = std::hypot(px - qx, py - qy);
        const double relative = d > 0.0 ? (d - distance) / d : 0.0;
        if (!c.robots.found || relative > c.robots.relative) c.robots = {true, relative, distance, t, j, k, px, py};
      }
    }
  }
  return c;
}

std::string ConstraintCheck::describe(const Group& g) const {
  std::string out;
  const std::string percent = fmt::format("{:.4g}", tolerance * 100.0);
  if (robots_violated()) {
    out = fmt::format("robots {} and {} pass {:.2f} apart at t = {:.2f} s, d = {:g} (tolerance {}% of d)",
                      g.robot(robots.robot).name, g.robot(robots.other).name, robots.value, robots.t,
                      g.min_distance(), percent);
  }
  if (obstacle_violated()) {
    const CircularObstacle& o = g.obstacles()[obstacle.other];
    out += fmt::format("{}robot {} is {:.2f} inside obstacle {} (centre ({:g}, {:g}), radius {:g}) at t = {:.2f} s, "
                       "position ({:.2f}, {:.2f}) (tolerance {}% of the radius)",
                       out.empty() ? "" : "; ", g.robot(obstacle.robot).name, -obstacle.value, obstacle.other,
                       o.x + g.origin_x(), o.y + g.origin_y(), o.radius, obstacle.t, obstacle.x + g.origin_x(),
                       obstacle.y + g.origin_y(), percent);
  }
  return out;
}

}  // namespace ocp_group
