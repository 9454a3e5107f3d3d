#include "ocp_group/refinement/geometric_starts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ocp_group {

namespace {

// The controls that carry robot j from x_a to x_b in time h, in the least-squares sense of one
// midpoint step (h·f(x_mid, u) ≈ x_b − x_a), clipped to the bounds: a few Gauss–Newton steps from
// the middle of the box, damped so that a direction the controls cannot move keeps its value.
Eigen::VectorXd fit_controls(const RobotModel& model, const Eigen::VectorXd& x_a, const Eigen::VectorXd& x_b,
                             double h, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  const Eigen::VectorXd x_mid = 0.5 * (x_a + x_b), dx = x_b - x_a;
  Eigen::VectorXd u = 0.5 * (lower + upper), f(model.state_size());
  Eigen::MatrixXd A, B;
  for (int it = 0; it < 4; ++it) {
    model.dynamics(x_mid.data(), u.data(), f.data());
    model.jacobians(x_mid.data(), u.data(), A, B);
    const Eigen::VectorXd r = h * f - dx;
    const Eigen::MatrixXd hB = h * B;
    const Eigen::MatrixXd normal = hB.transpose() * hB + 1e-9 * Eigen::MatrixXd::Identity(u.size(), u.size());
    u = (u - normal.ldlt().solve(hB.transpose() * r)).cwiseMax(lower).cwiseMin(upper);
  }
  return u;
}

}  // namespace

std::vector<StartGuess> straight_line_candidates(const Problem& p, double t_f, bool priorities) {
  const Group& g = p.group;
  const int R = g.robot_count(), n = g.state_size(), m = g.control_size(), samples = 40;
  const Eigen::VectorXd x0 = g.initial_state(), xf = g.target_state();
  const Eigen::VectorXd ul = g.control_lower(), uu = g.control_upper();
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
    StartGuess c{pattern.name, std::numeric_limits<double>::quiet_NaN(), {}};
    c.trajectory.state_size = n;
    c.trajectory.control_size = m;
    // States along the bent lines, through the models' path_state (headings along the travel).
    std::vector<Eigen::VectorXd> states(samples + 1, Eigen::VectorXd(n));
    for (int i = 0; i <= samples; ++i) {
      for (int j = 0; j < g.robot_count(); ++j) {
        const RobotModel& model = *g.robot(j).model;
        const int off = g.state_offset(j), ix = model.position_x_index(), iy = model.position_y_index();
        const double time_fraction = static_cast<double>(i) / samples, s = std::min(1.0, time_fraction / pattern.pace[j]);
        const double ds = time_fraction < pattern.pace[j] ? 1.0 / (pattern.pace[j] * t_f) : 0.0;  // ds/dt
        const double ax = x0[off + ix], ay = x0[off + iy];
        const double dx = xf[off + ix] - ax, dy = xf[off + iy] - ay, len = std::hypot(dx, dy);
        // Offset along the left normal of the direction of travel, half the robots' distance d mid-way.
        const double nx = len > 0.0 ? -dy / len : 0.0, ny = len > 0.0 ? dx / len : 0.0;
        const double amplitude = pattern.side[j] * 0.5 * g.min_distance();
        const double bend = amplitude * std::sin(std::numbers::pi * s);
        const double dbend = amplitude * std::numbers::pi * std::cos(std::numbers::pi * s);
        const double px = ax + s * dx + nx * bend, py = ay + s * dy + ny * bend;
        const double vx = (dx + nx * dbend) * ds, vy = (dy + ny * dbend) * ds;
        Eigen::Ref<Eigen::VectorXd> xj = states[i].segment(off, model.state_size());
        if (i == 0) xj = x0.segment(off, model.state_size());
        else if (s >= 1.0) xj = xf.segment(off, model.state_size());
        else model.path_state(x0.data() + off, px, py, vx, vy, xj.data());
      }
    }
    for (int i = 0; i <= samples; ++i) {
      std::vector<double> row(1 + n + m);
      row[0] = t_f * i / samples;
      for (int k = 0; k < n; ++k) row[1 + k] = states[i][k];
      const int a = std::min(i, samples - 1);  // the last sample repeats the last control
      for (int j = 0; j < g.robot_count(); ++j) {
        const RobotModel& model = *g.robot(j).model;
        const int off = g.state_offset(j), ns = model.state_size(), cu = g.control_offset(j), ms = model.control_size();
        const Eigen::VectorXd u = fit_controls(model, states[a].segment(off, ns), states[a + 1].segment(off, ns),
                                               t_f / samples, ul.segment(cu, ms), uu.segment(cu, ms));
        for (int k = 0; k < ms; ++k) row[1 + n + cu + k] = u[k];
      }
      c.trajectory.rows.push_back(std::move(row));
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace ocp_group
