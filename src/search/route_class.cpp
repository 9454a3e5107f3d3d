#include "ocp_group/search/route_class.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ocp_group {

namespace {

// The angle swept by the vector (x_a − x_b, y_a − y_b) along the rows, in half turns, rounded.
int half_turns(const Trajectory& t, int ax, int ay, double bx0, double by0, int bx, int by) {
  double swept = 0.0, previous = 0.0;
  bool first = true;
  for (const auto& row : t.rows) {
    const double* x = row.data() + 1;
    const double dx = x[ax] - (bx >= 0 ? x[bx] : bx0), dy = x[ay] - (by >= 0 ? x[by] : by0);
    const double angle = std::atan2(dy, dx);
    if (!first) {
      double step = angle - previous;
      if (step > std::numbers::pi) step -= 2 * std::numbers::pi;
      if (step < -std::numbers::pi) step += 2 * std::numbers::pi;
      swept += step;
    }
    previous = angle;
    first = false;
  }
  return static_cast<int>(std::lround(swept / std::numbers::pi));
}

void append(std::string& s, int v) { s += (v > 0 ? "+" : v < 0 ? "-" : "0") + (std::abs(v) > 1 ? std::to_string(std::abs(v)) : ""); }

}  // namespace

std::string route_class(const Group& g, const Trajectory& t) {
  std::string s = "o:";
  auto px = [&](int j) { return g.state_offset(j) + g.robot(j).model->position_x_index(); };
  auto py = [&](int j) { return g.state_offset(j) + g.robot(j).model->position_y_index(); };
  for (int j = 0; j < g.robot_count(); ++j) {
    if (j) s += ",";
    for (const CircularObstacle& o : g.obstacles()) append(s, half_turns(t, px(j), py(j), o.x, o.y, -1, -1));
  }
  s += "|p:";
  for (const auto& [j, k] : g.pairs()) append(s, half_turns(t, px(j), py(j), 0.0, 0.0, px(k), py(k)));
  return s;
}

bool RouteArchive::offer(const std::string& route, double value, const Eigen::VectorXd& q) {
  auto it = entries_.find(route);
  if (it != entries_.end() && it->second.value <= value) return false;
  entries_[route] = Entry{route, value, q};
  return true;
}

std::vector<RouteArchive::Entry> RouteArchive::best(int count) const {
  std::vector<Entry> all;
  for (const auto& [route, e] : entries_) all.push_back(e);
  // Ties broken by the class name, so the order never depends on the map's iteration.
  std::sort(all.begin(), all.end(), [](const Entry& a, const Entry& b) {
    return a.value != b.value ? a.value < b.value : a.route < b.route;
  });
  if (static_cast<int>(all.size()) > count) all.resize(count);
  return all;
}

}  // namespace ocp_group
