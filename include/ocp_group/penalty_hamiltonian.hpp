#pragma once
// The penalty Hamiltonian of SPEC §3 for a whole group:
//   H = −1 − a Σ μ²(φ) − b Σ μ²(χ) + Σ_j ψ^jᵀ f^j(x^j, u^j),
// its costate right-hand side ψ̇ = −∂H/∂x and the switching functions σ = g·∂H/∂u.
#include "ocp_group/group.hpp"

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

  const Group& group() const { return *group_; }

 private:
  const Group* group_;
  double a_;
  double b_;
};

// The control law (45)-(46), (51)-(54): the bang value on the side of σ, the special value inside the
// band |σ| < ε₀. Modes are −1 (lower bound), 0 (special), +1 (upper bound).
inline int control_mode(double sigma, double epsilon0) {
  if (sigma >= epsilon0) return 1;
  if (sigma <= -epsilon0) return -1;
  return 0;
}

}  // namespace ocp_group
