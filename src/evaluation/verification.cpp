#include "ocp_group/evaluation/verification.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "ocp_group/evaluation/controlled_state_system.hpp"
#include "ocp_group/evaluation/direct_evaluator.hpp"
#include "ocp_group/evaluation/indirect_evaluator.hpp"
#include "ocp_group/evaluation/integrator.hpp"

namespace ocp_group {

namespace {

void compare(std::vector<std::string>& out, const char* what, double search, double verified, double tol) {
  if (std::abs(search - verified) > tol) {
    std::ostringstream s;
    s << what << ": search " << search << ", verified " << verified << " (tolerance " << tol << ")";
    out.push_back(s.str());
  }
}

}  // namespace

std::unique_ptr<HeldControl> recorded_controls(const Trajectory& trajectory) {
  const int n = trajectory.state_size, m = trajectory.control_size;
  // Where several rows share a time the last one holds.
  std::vector<double> times;
  std::vector<std::vector<double>> values;
  for (const auto& row : trajectory.rows) {
    std::vector<double> u(row.begin() + 1 + n, row.begin() + 1 + n + m);
    if (!times.empty() && row[0] <= times.back()) {
      values.back() = std::move(u);
    } else {
      times.push_back(row[0]);
      values.push_back(std::move(u));
    }
  }
  if (times.empty()) return nullptr;
  return std::make_unique<HeldControl>(std::move(times), std::move(values));
}

Verification verify_controls(const Problem& p, const ControlSignal& control, const Evaluation& search,
                             const VerificationSettings& vs) {
  const Group& g = p.group;
  const int n = g.state_size(), m = g.control_size();
  Verification v;
  ControlledStateSystem system(p, control, /*early_stop=*/false);
  IntegratorSettings tight = p.integrator;
  tight.kind = IntegratorKind::kCvode;
  tight.rtol = vs.rtol;
  tight.atol = vs.atol;
  tight.max_steps = 1000000;
  tight.max_step = std::min(tight.max_step, 0.01);
  tight.output_dt = vs.sample_dt;
  CvodeWorkspace cvode(system.size(), 0, tight);
  std::vector<double> z(n + 2, 0.0);
  const Eigen::VectorXd x0 = g.initial_state();
  for (int i = 0; i < n; ++i) z[i] = x0[i];
  v.trajectory.state_size = n;
  v.trajectory.control_size = m;
  // The controls are defined up to the search's t_f: replay them for exactly that long.
  const IntegrationOutcome out = cvode.integrate(system, z, search.t_f, &v.trajectory);
  if (is_failure(out.status)) {
    v.message = std::string("verification integration failed: ") + to_string(out.status) + " " + out.message;
    return v;
  }
  v.simulated = true;
  v.t_f = out.t_final;
  v.terminal_error = g.terminal_error_sum(z.data());
  const CostValue cost = cost_value(p.cost, v.t_f, v.terminal_error, z[n], z[n + 1]);
  v.p_phi = cost.p_phi;
  v.p_chi = cost.p_chi;
  v.F = cost.F;
  v.J = cost.J;
  v.constraints = check_constraints(g, v.trajectory, p.constraint_tolerance);
  {
    // The reading an early-stopping replay would give (the first grid point with Σδ < ε), apart.
    ControlledStateSystem stopping(p, control, /*early_stop=*/true);
    CvodeWorkspace again(stopping.size(), 0, tight);
    std::vector<double> ze(n + 2, 0.0);
    for (int i = 0; i < n; ++i) ze[i] = x0[i];
    const IntegrationOutcome early = again.integrate(stopping, ze, search.t_f, nullptr);
    if (!is_failure(early.status) && early.t_final < v.t_f - 1e-12) {
      v.early_stop_t = early.t_final;
      v.early_stop_J = cost_value(p.cost, early.t_final, g.terminal_error_sum(ze.data()), ze[n], ze[n + 1]).J;
    }
  }
  for (const auto& row : v.trajectory.rows) {
    const double* x = row.data() + 1;
    for (int j = 0; j < g.robot_count(); ++j) {
      if (!g.obstacles().empty()) v.min_obstacle_clearance = std::min(v.min_obstacle_clearance, g.obstacle_clearance(x, j));
      if (g.robot_count() > 1) v.min_robot_distance = std::min(v.min_robot_distance, g.nearest_robot_distance(x, j));
    }
  }
  compare(v.discrepancies, "J", search.J, v.J, vs.tolerance_J);
  compare(v.discrepancies, "t_f", search.t_f, v.t_f, vs.tolerance_t_f);
  compare(v.discrepancies, "terminal_error", search.sum_delta, v.terminal_error, vs.tolerance_sum_delta);
  v.message = v.discrepancies.empty() ? "search and verification agree" : "search and verification differ";
  return v;
}

Verification verify(const ShootingEvaluator& evaluator, std::span<const double> q, const Evaluation& search,
                    const Trajectory& search_trajectory, const VerificationSettings& vs) {
  const Problem& p = evaluator.problem();
  const Group& g = p.group;
  const int n = g.state_size(), m = g.control_size();
  Verification v;

  std::vector<double> qcopy(q.begin(), q.end());
  std::unique_ptr<ControlSignal> control;
  if (evaluator.method() == Method::kDirect) {
    auto nodes = std::make_unique<NodeControl>(static_cast<const DirectEvaluator&>(evaluator));
    nodes->set_vector(qcopy);
    control = std::move(nodes);
  } else {
    control = recorded_controls(search_trajectory);
    if (!control) {
      v.message = "no search trajectory to replay";
      return v;
    }
  }

  v = verify_controls(p, *control, search, vs);
  if (!v.simulated) return v;
  if (evaluator.method() == Method::kPmp && !search_trajectory.rows.empty()) {
    const auto& h = static_cast<const IndirectEvaluator&>(evaluator).hamiltonian();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& row : search_trajectory.rows) {
      const double value = h.value(row.data() + 1, row.data() + 1 + n + m, row.data() + 1 + n);
      lo = std::min(lo, value);
      hi = std::max(hi, value);
    }
    v.hamiltonian_drift = hi - lo;
  }
  return v;
}

}  // namespace ocp_group
