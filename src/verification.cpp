#include "ocp_group/verification.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "ocp_group/direct_evaluator.hpp"
#include "ocp_group/indirect_evaluator.hpp"
#include "ocp_group/integrator.hpp"

namespace ocp_group {

namespace {

// The states alone under a given control signal u(t).
class ReplaySystem final : public HybridSystem {
 public:
  using Control = std::function<void(double t, double* u)>;
  ReplaySystem(const Problem& p, Control control, std::vector<double> breakpoints)
      : p_(p), control_(std::move(control)), breakpoints_(std::move(breakpoints)),
        n_(p.group.state_size()), u_(p.group.control_size()) {}
  int size() const override { return n_ + 2; }
  void rhs(double t, const double* z, double* dz) override {
    const Group& g = p_.group;
    control_(t, u_.data());
    for (int j = 0; j < g.robot_count(); ++j)
      g.robot(j).model->dynamics(z + g.state_offset(j), u_.data() + g.control_offset(j), dz + g.state_offset(j));
    dz[n_] = g.obstacle_penalty(z);
    dz[n_ + 1] = g.collision_penalty(z);
  }
  void set_modes_from_state(double, const double*) override {}
  int switch_root_count() const override { return 0; }
  void switch_roots(double, const double*, double*) override {}
  void on_switch(double, const double*, const int*) override {}
  double stop_function(const double* z) const override {
    return p_.group.terminal_error_sum(z) - p_.cost.epsilon;
  }
  std::span<const double> breakpoints() const override { return breakpoints_; }
  void record(double t, const double* z, std::vector<double>& row) override {
    control_(t, u_.data());
    row.assign(z, z + n_);
    row.insert(row.begin(), t);
    row.insert(row.end(), u_.begin(), u_.end());
  }

 private:
  const Problem& p_;
  Control control_;
  std::vector<double> breakpoints_;
  int n_;
  std::vector<double> u_;
};

void compare(std::vector<std::string>& out, const char* what, double search, double verified, double tol) {
  if (std::abs(search - verified) > tol) {
    std::ostringstream s;
    s << what << ": search " << search << ", verified " << verified << " (tolerance " << tol << ")";
    out.push_back(s.str());
  }
}

}  // namespace

Verification verify(const ShootingEvaluator& evaluator, std::span<const double> q, const Evaluation& search,
                    const Trajectory& search_trajectory, const VerificationSettings& vs) {
  const Problem& p = evaluator.problem();
  const Group& g = p.group;
  const int n = g.state_size(), m = g.control_size();
  Verification v;

  ReplaySystem::Control control;
  std::vector<double> breaks;
  if (evaluator.method() == Method::kDirect) {
    const auto& direct = static_cast<const DirectEvaluator&>(evaluator);
    std::vector<double> qcopy(q.begin(), q.end());
    control = [&direct, qcopy](double t, double* u) { direct.control_at(qcopy, t, u); };
    for (int k = 1; k < direct.node_count(); ++k) breaks.push_back(k * p.direct.dt);
  } else {
    // Zero-order hold of the recorded controls; where several rows share a time the last one holds.
    std::vector<double> times;
    std::vector<std::vector<double>> values;
    for (const auto& row : search_trajectory.rows) {
      std::vector<double> u(row.begin() + 1 + n, row.begin() + 1 + n + m);
      if (!times.empty() && row[0] <= times.back()) {
        values.back() = std::move(u);
      } else {
        times.push_back(row[0]);
        values.push_back(std::move(u));
      }
    }
    if (times.empty()) {
      v.message = "no search trajectory to replay";
      return v;
    }
    for (std::size_t k = 1; k < times.size(); ++k)
      if (values[k] != values[k - 1]) breaks.push_back(times[k]);
    control = [times, values](double t, double* u) {
      std::size_t k = std::upper_bound(times.begin(), times.end(), t) - times.begin();
      k = k == 0 ? 0 : k - 1;
      std::copy(values[k].begin(), values[k].end(), u);
    };
  }

  ReplaySystem system(p, control, breaks);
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
  v.p_phi = p.cost.a * z[n];
  v.p_chi = p.cost.b * z[n + 1];
  v.F = p.cost.c * v.terminal_error + v.p_phi + v.p_chi;
  v.J = v.t_f + v.F;
  for (const auto& row : v.trajectory.rows) {
    const double* x = row.data() + 1;
    for (int j = 0; j < g.robot_count(); ++j) {
      if (!g.obstacles().empty()) v.min_obstacle_clearance = std::min(v.min_obstacle_clearance, g.obstacle_clearance(x, j));
      if (g.robot_count() > 1) v.min_robot_distance = std::min(v.min_robot_distance, g.nearest_robot_distance(x, j));
    }
  }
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
  compare(v.discrepancies, "J", search.J, v.J, vs.tolerance_J);
  compare(v.discrepancies, "t_f", search.t_f, v.t_f, vs.tolerance_t_f);
  compare(v.discrepancies, "terminal_error", search.sum_delta, v.terminal_error, vs.tolerance_sum_delta);
  v.message = v.discrepancies.empty() ? "search and verification agree" : "search and verification differ";
  return v;
}

}  // namespace ocp_group
