#include "ocp_group/direct_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ocp_group/integrator.hpp"

namespace ocp_group {

namespace {

// z = [x (n), ∫Σμ²(φ), ∫Σμ²(χ)]; the control is a function of time alone.
class DirectSystem final : public HybridSystem {
 public:
  DirectSystem(const Problem& problem, const DirectEvaluator& evaluator, std::span<const double> node_times)
      : problem_(problem), evaluator_(evaluator), node_times_(node_times),
        n_(problem.group.state_size()), u_(problem.group.control_size()) {}

  void set_vector(std::span<const double> q) { q_ = q; }
  int size() const override { return n_ + 2; }

  void rhs(double t, const double* z, double* dz) override {
    const Group& g = problem_.group;
    evaluator_.control_at(q_, t, u_.data());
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
    return problem_.group.terminal_error_sum(z) - problem_.cost.epsilon;
  }
  std::span<const double> breakpoints() const override { return node_times_; }
  void record(double t, const double* z, std::vector<double>& row) override {
    evaluator_.control_at(q_, t, u_.data());
    row.clear();
    row.push_back(t);
    row.insert(row.end(), z, z + n_);
    row.insert(row.end(), u_.begin(), u_.end());
  }

 private:
  const Problem& problem_;
  const DirectEvaluator& evaluator_;
  std::span<const double> node_times_;
  std::span<const double> q_;
  int n_;
  std::vector<double> u_;
};

class DirectScratch final : public EvaluatorScratch {
 public:
  DirectScratch(const Problem& p, const DirectEvaluator& e, std::span<const double> nodes, const IntegratorSettings& s)
      : settings(s), system(p, e, nodes), z(system.size()) {
    if (s.kind == IntegratorKind::kCvode) cvode = std::make_unique<CvodeWorkspace>(system.size(), 0, s);
  }
  IntegratorSettings settings;
  DirectSystem system;
  std::vector<double> z;
  std::unique_ptr<CvodeWorkspace> cvode;
};

}  // namespace

DirectEvaluator::DirectEvaluator(const Problem& problem)
    : ShootingEvaluator(problem), nodes_(problem.direct.node_count()) {
  const int m = problem.group.control_size();
  const int d = nodes_ * m + 1;
  space_.lower.setConstant(d, problem.direct.node_lower);
  space_.upper.setConstant(d, problem.direct.node_upper);
  space_.lower[d - 1] = problem.direct.shift_lower;
  space_.upper[d - 1] = problem.direct.shift_upper;
  for (int k = 1; k < nodes_; ++k) node_times_.push_back(k * problem.direct.dt);
}

void DirectEvaluator::control_at(std::span<const double> q, double t, double* u) const {
  const Group& g = problem().group;
  const double dt = problem().direct.dt;
  int k = static_cast<int>(std::floor(t / dt));
  double s = t / dt - k;
  if (k >= nodes_ - 1) {  // after the last node the control holds its value
    k = nodes_ - 1;
    s = 0.0;
  } else if (k < 0) {
    k = 0;
    s = 0.0;
  }
  int c = 0;
  for (int j = 0; j < g.robot_count(); ++j) {
    const Robot& r = g.robot(j);
    for (int i = 0; i < r.model->control_size(); ++i, ++c) {
      const double* nodes = q.data() + c * nodes_;
      const double raw = s == 0.0 ? nodes[k] : nodes[k] + (nodes[k + 1] - nodes[k]) * s;
      u[c] = std::clamp(raw, r.control_lower[i], r.control_upper[i]);
    }
  }
}

std::vector<std::string> DirectEvaluator::parameter_names() const {
  std::vector<std::string> names;
  for (const Robot& r : problem().group.robots())
    for (const std::string& c : r.model->control_names())
      for (int k = 0; k < nodes_; ++k) names.push_back(r.name + "." + c + "[" + std::to_string(k) + "]");
  names.push_back("q_T");
  return names;
}

std::vector<std::string> DirectEvaluator::trajectory_columns() const {
  std::vector<std::string> cols;
  for (const Robot& r : problem().group.robots())
    for (const std::string& s : r.model->state_names()) cols.push_back(r.name + "_" + s);
  for (const Robot& r : problem().group.robots())
    for (const std::string& c : r.model->control_names()) cols.push_back(r.name + "_" + c);
  return cols;
}

std::unique_ptr<EvaluatorScratch> DirectEvaluator::make_scratch(const IntegratorSettings* settings) const {
  return std::make_unique<DirectScratch>(problem(), *this, node_times_, settings ? *settings : problem().integrator);
}

Evaluation DirectEvaluator::evaluate(std::span<const double> q, EvaluatorScratch& scratch_base,
                                     Trajectory* trajectory) const {
  auto& s = dynamic_cast<DirectScratch&>(scratch_base);
  const Group& g = problem().group;
  const int n = g.state_size();
  if (q.size() != static_cast<std::size_t>(dimension()))
    throw std::invalid_argument("DirectEvaluator: search vector has " + std::to_string(q.size()) +
                                " components, expected " + std::to_string(dimension()));
  const Eigen::VectorXd x0 = g.initial_state();
  for (int i = 0; i < n; ++i) s.z[i] = x0[i];
  s.z[n] = 0.0;
  s.z[n + 1] = 0.0;
  s.system.set_vector(q);
  const double t_lim = problem().direct.t_plus + q[q.size() - 1];
  if (trajectory) {
    trajectory->state_size = n;
    trajectory->control_size = g.control_size();
    trajectory->has_costates = false;
    trajectory->clear();
  }
  const IntegrationOutcome out = s.cvode ? s.cvode->integrate(s.system, s.z, t_lim, trajectory)
                                         : integrate_rk4(s.system, s.z, t_lim, s.settings, trajectory);
  return finish(out.status, out.t_final, s.z.data(), s.z[n], s.z[n + 1], out.stats, out.message);
}

}  // namespace ocp_group
