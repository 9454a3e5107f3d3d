#include "ocp_group/problem/layout_shift.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ocp_group {

LayoutShift layout_shift(const Problem& p) {
  const Group& g = p.group;
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  const auto take = [&](double x, double y, double r) {
    lo_x = std::min(lo_x, x - r);
    hi_x = std::max(hi_x, x + r);
    lo_y = std::min(lo_y, y - r);
    hi_y = std::max(hi_y, y + r);
  };
  for (const Robot& r : g.robots()) {
    if (!r.model) return {};
    const int ix = r.model->position_x_index(), iy = r.model->position_y_index();
    if (r.initial.size() <= std::max(ix, iy) || r.target.size() <= std::max(ix, iy)) return {};
    take(r.initial[ix], r.initial[iy], 0.0);
    take(r.target[ix], r.target[iy], 0.0);
  }
  for (const CircularObstacle& o : g.obstacles()) take(o.x, o.y, o.radius);
  if (!(lo_x <= hi_x && lo_y <= hi_y)) return {};
  const double size = std::max({hi_x - lo_x, hi_y - lo_y, g.min_distance()});
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  if (!(size > 0.0) || !std::isfinite(size) || !(std::hypot(cx, cy) > size)) return {};
  const double quantum = std::exp2(std::ceil(std::log2(size)));
  return {std::round(cx / quantum) * quantum, std::round(cy / quantum) * quantum};
}

Problem shifted_problem(const Problem& p, const LayoutShift& s) {
  Problem out = p;
  std::vector<Robot> robots = p.group.robots();
  for (Robot& r : robots) {
    const int ix = r.model->position_x_index(), iy = r.model->position_y_index();
    r.initial[ix] -= s.x;
    r.initial[iy] -= s.y;
    r.target[ix] -= s.x;
    r.target[iy] -= s.y;
  }
  std::vector<CircularObstacle> obstacles = p.group.obstacles();
  for (CircularObstacle& o : obstacles) {
    o.x -= s.x;
    o.y -= s.y;
  }
  out.group = Group(std::move(robots), std::move(obstacles), p.group.min_distance());
  out.group.set_origin(p.group.origin_x() + s.x, p.group.origin_y() + s.y);
  return out;
}

void unshift_rows(const Group& g, const LayoutShift& s, Trajectory& t) {
  if (!s.any()) return;
  for (auto& row : t.rows)
    for (int j = 0; j < g.robot_count(); ++j) {
      const RobotModel& m = *g.robot(j).model;
      const std::size_t ix = 1 + g.state_offset(j) + m.position_x_index(), iy = 1 + g.state_offset(j) + m.position_y_index();
      if (iy < row.size() && ix < row.size()) {
        row[ix] += s.x;
        row[iy] += s.y;
      }
    }
}

}  // namespace ocp_group
