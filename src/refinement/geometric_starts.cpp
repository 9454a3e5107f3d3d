#include "ocp_group/refinement/geometric_starts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "ocp_group/refinement/path_trajectory.hpp"

namespace ocp_group {

std::vector<StartGuess> straight_line_candidates(const Problem& p, double t_f, bool priorities) {
  const Group& g = p.group;
  const int R = g.robot_count(), samples = 40;
  const Eigen::VectorXd x0 = g.initial_state(), xf = g.target_state();
  // A pattern gives each robot a side to bend to (+1 left, −1 right, 0 straight) and a pace: the
  // fraction of t_f in which it covers its line (then holds at its target).
  struct Pattern {
    std::string name;
    std::vector<double> side, pace;
  };
  std::vector<Pattern> patterns = {{"keep_left", std::vector<double>(R, 1.0), std::vector<double>(R, 1.0)},
                                   {"keep_right", std::vector<double>(R, -1.0), std::vector<double>(R, 1.0)}};
  if (priorities && R >= 2)
    for (int j = 0; j < R; ++j) {
      // Who yields: robot j drives straight through in 2/3 of the time, the others keep left behind it.
      Pattern q{"priority_" + g.robot(j).name, std::vector<double>(R, 1.0), std::vector<double>(R, 1.0)};
      q.side[j] = 0.0;
      q.pace[j] = 2.0 / 3.0;
      patterns.push_back(std::move(q));
    }
  std::vector<StartGuess> out;
  for (const Pattern& pattern : patterns) {
    // The bent lines: robot j covers its line in the fraction pace_j of t_f, then holds at its target.
    const GroupPaths bent = [&](int j, double time_fraction) {
      const RobotModel& model = *g.robot(j).model;
      const int off = g.state_offset(j), ix = model.position_x_index(), iy = model.position_y_index();
      const double s = std::min(1.0, time_fraction / pattern.pace[j]);
      const double ds = time_fraction < pattern.pace[j] ? 1.0 / (pattern.pace[j] * t_f) : 0.0;  // ds/dt
      const double ax = x0[off + ix], ay = x0[off + iy];
      const double dx = xf[off + ix] - ax, dy = xf[off + iy] - ay, len = std::hypot(dx, dy);
      // Offset along the left normal of the direction of travel, half the robots' distance d mid-way.
      const double nx = len > 0.0 ? -dy / len : 0.0, ny = len > 0.0 ? dx / len : 0.0;
      const double amplitude = pattern.side[j] * 0.5 * g.min_distance();
      const double bend = amplitude * std::sin(std::numbers::pi * s);
      const double dbend = amplitude * std::numbers::pi * std::cos(std::numbers::pi * s);
      return PathPoint{ax + s * dx + nx * bend, ay + s * dy + ny * bend, (dx + nx * dbend) * ds,
                       (dy + ny * dbend) * ds, s >= 1.0};
    };
    out.push_back({pattern.name, std::numeric_limits<double>::quiet_NaN(), trajectory_along_paths(g, t_f, samples, bent, default_path_ease(R))});
  }
  return out;
}

}  // namespace ocp_group
