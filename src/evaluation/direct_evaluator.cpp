#include "ocp_group/evaluation/direct_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ocp_group/evaluation/integrator.hpp"

namespace ocp_group {

namespace {

class DirectScratch final : public EvaluatorScratch {
 public:
  DirectScratch(const Problem& p, const DirectEvaluator& e, const IntegratorSettings& s)
      : control(e), system(p, control), z(system.size()), integrator(s, system.size(), 0) {}
  NodeControl control;
  ControlledStateSystem system;
  std::vector<double> z;
  Integrator integrator;
};

}  // namespace

DirectEvaluator::DirectEvaluator(const Problem& problem)
    : ShootingEvaluator(problem), layout_(SearchLayout::of(problem, Method::kDirect)) {
  const int d = layout_.dimension(), t = layout_.time_index();
  space_.lower.setConstant(d, problem.direct.node_lower);
  space_.upper.setConstant(d, problem.direct.node_upper);
  space_.lower[t] = problem.direct.shift_lower;
  space_.upper[t] = problem.direct.shift_upper;
  for (int k = 1; k < layout_.nodes; ++k) node_times_.push_back(k * problem.direct.dt);
  enable_batch_kernel();
}

void DirectEvaluator::control_at(std::span<const double> q, double t, double* u) const {
  const Group& g = problem().group;
  const double dt = problem().direct.dt;
  int k = static_cast<int>(std::floor(t / dt));
  double s = t / dt - k;
  if (k >= layout_.nodes - 1) {  // after the last node the control holds its value
    k = layout_.nodes - 1;
    s = 0.0;
  } else if (k < 0) {
    k = 0;
    s = 0.0;
  }
  int c = 0;
  for (int j = 0; j < g.robot_count(); ++j) {
    const Robot& r = g.robot(j);
    for (int i = 0; i < r.model->control_size(); ++i, ++c) {
      const double* nodes = q.data() + layout_.node_index(c, 0);
      const double raw = s == 0.0 ? nodes[k] : nodes[k] + (nodes[k + 1] - nodes[k]) * s;
      u[c] = std::clamp(raw, r.control_lower[i], r.control_upper[i]);
    }
  }
}

std::span<const double> NodeControl::breakpoints() const { return evaluator_.node_times(); }

std::vector<std::string> DirectEvaluator::parameter_names() const {
  std::vector<std::string> names(layout_.dimension());
  int component = 0;
  for (const Robot& r : problem().group.robots())
    for (const std::string& c : r.model->control_names()) {
      for (int k = 0; k < layout_.nodes; ++k)
        names[layout_.node_index(component, k)] = r.name + "." + c + "[" + std::to_string(k) + "]";
      ++component;
    }
  names[layout_.time_index()] = "q_T";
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
  auto s = std::make_unique<DirectScratch>(problem(), *this, settings ? *settings : problem().integrator);
  s->problem_integrator = settings == nullptr;
  return s;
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
  s.control.set_vector(q);
  const double t_lim = problem().direct.t_plus + q[layout_.time_index()];
  if (trajectory) {
    trajectory->state_size = n;
    trajectory->control_size = g.control_size();
    trajectory->has_costates = false;
    trajectory->clear();
  }
  const IntegrationOutcome out = s.integrator.integrate(s.system, s.z, t_lim, trajectory);
  return finish(out.status, out.t_final, s.z.data(), s.z[n], s.z[n + 1], out.stats, out.message);
}

}  // namespace ocp_group
