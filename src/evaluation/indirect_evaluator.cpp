#include "ocp_group/evaluation/indirect_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ocp_group/evaluation/integrator.hpp"

namespace ocp_group {

namespace {

// z = [x (n), ψ (n), ∫Σμ²(φ), ∫Σμ²(χ)]; modes hold one of −1, 0, +1 per control component.
class IndirectSystem final : public HybridSystem {
 public:
  IndirectSystem(const Problem& problem, const PenaltyHamiltonian& h)
      : group_(problem.group),
        h_(h),
        eps_(problem.cost.epsilon),
        n_(group_.state_size()),
        m_(group_.control_size()),
        epsilon0_(problem.cost.epsilon0),
        lower_(m_),
        upper_(m_),
        special_(m_),
        modes_(m_, 0),
        sigma_(m_),
        u_(m_) {
    Eigen::VectorXd::Map(lower_.data(), m_) = group_.control_lower();
    Eigen::VectorXd::Map(upper_.data(), m_) = group_.control_upper();
  }

  void set_special(const double* s) {
    for (int i = 0; i < m_; ++i) special_[i] = std::clamp(s[i], lower_[i], upper_[i]);
  }

  int size() const override { return 2 * n_ + 2; }

  // The modes are held (CVODE: between events; RK4: over a step), so the controls are constants here.
  void rhs(double, const double* z, double* dz) override {
    controls_from_modes(modes_, lower_, upper_, special_, u_);
    h_.state_costate_integrands(z, z + n_, u_.data(), dz, dz + n_, dz + 2 * n_, dz + 2 * n_ + 1);
  }

  void set_modes_from_state(double, const double* z) override {
    h_.switching(z, z + n_, sigma_.data());
    for (int i = 0; i < m_; ++i) modes_[i] = control_mode(sigma_[i], epsilon0_);
  }

  int switch_root_count() const override { return 2 * m_; }

  void switch_roots(double, const double* z, double* g) override {
    h_.switching(z, z + n_, sigma_.data());
    for (int i = 0; i < m_; ++i) {
      g[2 * i] = sigma_[i] - epsilon0_;
      g[2 * i + 1] = sigma_[i] + epsilon0_;
    }
  }

  void on_switch(double, const double*, const int* dir) override {
    for (int i = 0; i < m_; ++i) {
      if (dir[2 * i] > 0) modes_[i] = 1;            // σ rose through +ε₀
      else if (dir[2 * i] < 0) modes_[i] = 0;       // σ fell into the band from above
      if (dir[2 * i + 1] < 0) modes_[i] = -1;       // σ fell through −ε₀
      else if (dir[2 * i + 1] > 0) modes_[i] = 0;   // σ rose into the band from below
    }
  }

  double stop_function(const double* z) const override { return group_.terminal_error_sum(z) - eps_; }
  std::span<const double> breakpoints() const override { return {}; }

  void record(double t, const double* z, std::vector<double>& row) override {
    h_.switching(z, z + n_, sigma_.data());
    controls_from_modes(modes_, lower_, upper_, special_, u_);
    row.clear();
    row.push_back(t);
    row.insert(row.end(), z, z + n_);
    row.insert(row.end(), u_.begin(), u_.end());
    row.insert(row.end(), z + n_, z + 2 * n_);
    row.insert(row.end(), sigma_.begin(), sigma_.end());
  }

 private:
  const Group& group_;
  const PenaltyHamiltonian& h_;
  double eps_;
  int n_, m_;
  double epsilon0_;
  std::vector<double> lower_, upper_, special_;
  std::vector<int> modes_;
  std::vector<double> sigma_, u_;
};

class IndirectScratch final : public EvaluatorScratch {
 public:
  IndirectScratch(const Problem& p, const PenaltyHamiltonian& h, const IntegratorSettings& s)
      : system(p, h), z(system.size()), integrator(s, system.size(), system.switch_root_count()) {}
  IndirectSystem system;
  std::vector<double> z;
  Integrator integrator;
};

}  // namespace

IndirectEvaluator::IndirectEvaluator(const Problem& problem)
    : ShootingEvaluator(problem), hamiltonian_(problem.group, problem.cost.a, problem.cost.b) {
  const Group& g = problem.group;
  for (const Robot& r : g.robots())
    if (!r.model->control_affine())
      throw std::invalid_argument("the indirect method needs control-affine models; '" +
                                  std::string(r.model->name()) + "' is not");
  const SearchLayout l = SearchLayout::of(problem, Method::kPmp);
  const int n = l.states, m = l.controls;
  space_.lower.resize(l.dimension());
  space_.upper.resize(l.dimension());
  space_.lower.segment(l.costate_index(0), n).setConstant(problem.pmp.psi_lower);
  space_.upper.segment(l.costate_index(0), n).setConstant(problem.pmp.psi_upper);
  space_.lower[l.time_index()] = problem.pmp.shift_lower;
  space_.upper[l.time_index()] = problem.pmp.shift_upper;
  space_.lower.segment(l.special_index(0), m) = g.control_lower();
  space_.upper.segment(l.special_index(0), m) = g.control_upper();
  space_.sphere_begin = l.costate_index(0);
  space_.sphere_size = n;
  enable_batch_kernel();
}

std::vector<std::string> IndirectEvaluator::parameter_names() const {
  const Group& g = problem().group;
  const SearchLayout l = layout();
  std::vector<std::string> names(l.dimension());
  int i = 0, c = 0;
  for (const Robot& r : g.robots())
    for (const std::string& s : r.model->state_names()) names[l.costate_index(i++)] = r.name + ".psi_" + s + "(0)";
  names[l.time_index()] = "q_T";
  for (const Robot& r : g.robots())
    for (const std::string& u : r.model->control_names()) names[l.special_index(c++)] = r.name + ".special_" + u;
  return names;
}

std::vector<std::string> IndirectEvaluator::trajectory_columns() const {
  const Group& g = problem().group;
  std::vector<std::string> cols;
  for (const Robot& r : g.robots())
    for (const std::string& s : r.model->state_names()) cols.push_back(r.name + "_" + s);
  for (const Robot& r : g.robots())
    for (const std::string& c : r.model->control_names()) cols.push_back(r.name + "_" + c);
  for (const Robot& r : g.robots())
    for (const std::string& s : r.model->state_names()) cols.push_back(r.name + "_psi_" + s);
  for (const Robot& r : g.robots())
    for (const std::string& c : r.model->control_names()) cols.push_back(r.name + "_sigma_" + c);
  return cols;
}

std::unique_ptr<EvaluatorScratch> IndirectEvaluator::make_scratch(const IntegratorSettings* settings) const {
  auto s = std::make_unique<IndirectScratch>(problem(), hamiltonian_, settings ? *settings : problem().integrator);
  s->problem_integrator = settings == nullptr;
  return s;
}

Evaluation IndirectEvaluator::evaluate(std::span<const double> q, EvaluatorScratch& scratch_base,
                                       Trajectory* trajectory) const {
  auto& s = dynamic_cast<IndirectScratch&>(scratch_base);
  const Group& g = problem().group;
  const SearchLayout l = layout();
  const int n = l.states, m = l.controls;
  if (static_cast<int>(q.size()) != l.dimension())
    throw std::invalid_argument("IndirectEvaluator: search vector has " + std::to_string(q.size()) +
                                " components, expected " + std::to_string(l.dimension()));
  const Eigen::VectorXd x0 = g.initial_state();
  const double* psi0 = q.data() + l.costate_index(0);
  double norm2 = 0.0;
  for (int i = 0; i < n; ++i) norm2 += psi0[i] * psi0[i];
  const double inv = norm2 > 0.0 ? 1.0 / std::sqrt(norm2) : 0.0;  // (16): ψ(0) on the unit sphere
  for (int i = 0; i < n; ++i) {
    s.z[i] = x0[i];
    s.z[n + i] = psi0[i] * inv;
  }
  s.z[2 * n] = 0.0;
  s.z[2 * n + 1] = 0.0;
  s.system.set_special(q.data() + l.special_index(0));
  const double t_lim = problem().pmp.t_plus + q[l.time_index()];
  if (trajectory) {
    trajectory->state_size = n;
    trajectory->control_size = m;
    trajectory->has_costates = true;
    trajectory->clear();
  }
  const IntegrationOutcome out = s.integrator.integrate(s.system, s.z, t_lim, trajectory);
  return finish(out.status, out.t_final, s.z.data(), s.z[2 * n], s.z[2 * n + 1], out.stats, out.message);
}

}  // namespace ocp_group
