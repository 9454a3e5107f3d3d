#include "ocp_group/refinement/path_trajectory.hpp"

#include <algorithm>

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

// The stacked states at the samples: the initial state, then every robot's path through path_state.
std::vector<Eigen::VectorXd> states_along_paths(const Group& g, int samples, const GroupPaths& paths) {
  const int n = g.state_size();
  const Eigen::VectorXd x0 = g.initial_state(), xf = g.target_state();
  std::vector<Eigen::VectorXd> states(samples + 1, Eigen::VectorXd(n));
  for (int i = 0; i <= samples; ++i)
    for (int j = 0; j < g.robot_count(); ++j) {
      const RobotModel& model = *g.robot(j).model;
      const int off = g.state_offset(j);
      Eigen::Ref<Eigen::VectorXd> xj = states[i].segment(off, model.state_size());
      if (i == 0) {
        xj = x0.segment(off, model.state_size());
        continue;
      }
      const PathPoint p = paths(j, static_cast<double>(i) / samples);
      if (p.at_target) xj = xf.segment(off, model.state_size());
      else model.path_state(x0.data() + off, p.x, p.y, p.vx, p.vy, xj.data());
    }
  return states;
}

}  // namespace

Trajectory trajectory_along_paths(const Group& g, double t_f, int samples, const GroupPaths& paths) {
  const int n = g.state_size(), m = g.control_size();
  const Eigen::VectorXd ul = g.control_lower(), uu = g.control_upper();
  const std::vector<Eigen::VectorXd> states = states_along_paths(g, samples, paths);
  Trajectory t;
  t.state_size = n;
  t.control_size = m;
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
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace ocp_group
