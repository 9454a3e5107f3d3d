#pragma once
// The penalty Hamiltonian of SPEC §3 for a whole group:
//   H = −1 − a Σ μ²(φ) − b Σ μ²(χ) + Σ_j ψ^jᵀ f^j(x^j, u^j),
// its costate right-hand side ψ̇ = −∂H/∂x and the switching functions σ = g·∂H/∂u.
#include "ocp_group/evaluation/control_law.hpp"
#include "ocp_group/problem/group.hpp"

namespace ocp_group {

class PenaltyHamiltonian {
 public:
  PenaltyHamiltonian(const Group& group, double a, double b) : group_(&group), a_(a), b_(b) {}

  double value(const double* x, const double* psi, const double* u) const;
  // dx = f(x, u), dpsi = −∂H/∂x (model share by closed form where the model has one).
  void state_costate(const double* x, const double* psi, const double* u, double* dx, double* dpsi) const;
  // The same with every model's share by automatic differentiation.
  void state_costate_autodiff(const double* x, const double* psi, const double* u, double* dx,
                              double* dpsi) const;
  void switching(const double* x, const double* psi, double* sigma) const;
  // state_costate plus the two penalty integrands Σμ²(φ), Σμ²(χ), in one pass over the penalties:
  // the evaluator's hot path.
  void state_costate_integrands(const double* x, const double* psi, const double* u, double* dx, double* dpsi,
                                double* obstacle_integrand, double* collision_integrand) const;

  const Group& group() const { return *group_; }

 private:
  const Group* group_;
  double a_;
  double b_;
};

}  // namespace ocp_group
