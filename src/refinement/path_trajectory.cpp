#include "ocp_group/refinement/path_trajectory.hpp"

#include <algorithm>
#include <cmath>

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

// The stacked states at the samples: the initial state, then every robot's path through path_state,
// each sample's heading branch chosen next to the sample before (a bend past 90° from the start's
// heading never flips it), or the target state once the robot has arrived; then both ends eased in
// (trajectory_along_paths).
std::vector<Eigen::VectorXd> states_along_paths(const Group& g, int samples, const GroupPaths& paths,
                                                double ease_share) {
  const int n = g.state_size();
  const Eigen::VectorXd x0 = g.initial_state(), xf = g.target_state();
  std::vector<Eigen::VectorXd> states(samples + 1, Eigen::VectorXd(n));
  states[0] = x0;
  const int ease = static_cast<int>(std::lround(ease_share * samples));
  for (int j = 0; j < g.robot_count(); ++j) {
    const RobotModel& model = *g.robot(j).model;
    const int off = g.state_offset(j), ns = model.state_size();
    int arrival = samples + 1;  // the first sample at the target (samples + 1: none)
    for (int i = 1; i <= samples; ++i) {
      Eigen::Ref<Eigen::VectorXd> xj = states[i].segment(off, ns);
      const PathPoint p = paths(j, static_cast<double>(i) / samples);
      if (p.at_target) {
        xj = xf.segment(off, ns);
        arrival = std::min(arrival, i);
      } else {
        model.path_state(states[i - 1].data() + off, p.x, p.y, p.vx, p.vy, xj.data());
      }
    }
    const int last = std::min(arrival - 1, samples);  // the last sample on the path
    if (last < 1 || ease < 1) continue;
    Eigen::VectorXd from_start = x0.segment(off, ns) - states[1].segment(off, ns);
    Eigen::VectorXd to_end = xf.segment(off, ns) - states[last].segment(off, ns);
    for (int c : {model.position_x_index(), model.position_y_index()}) from_start[c] = to_end[c] = 0.0;
    for (int i = 1; i <= last; ++i) {
      const double w_start = std::max(0.0, 1.0 - static_cast<double>(i) / ease);
      const double w_end = std::max(0.0, 1.0 - static_cast<double>(arrival - i) / ease);
      states[i].segment(off, ns) += w_start * from_start + w_end * to_end;
    }
  }
  return states;
}

}  // namespace

Trajectory trajectory_along_paths(const Group& g, double t_f, int samples, const GroupPaths& paths,
                                  double ease_share) {
  const int n = g.state_size(), m = g.control_size();
  const Eigen::VectorXd ul = g.control_lower(), uu = g.control_upper();
  const std::vector<Eigen::VectorXd> states = states_along_paths(g, samples, paths, ease_share);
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
