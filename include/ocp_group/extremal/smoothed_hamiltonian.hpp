#pragma once
// The smoothed penalty Hamiltonian of a group of control-affine robots. With the box [lo, hi],
// c = (hi + lo)/2, r = (hi − lo)/2 and σ = ∂H/∂u = Bᵀψ, the control
//   u = c + r·tanh(σ/ε)
// maximises H + ε·Σ r·β((u − c)/r), β(v) = −[(1+v)/2·ln(1+v) + (1−v)/2·ln(1−v)], and the maximum is
//   H_ε(x, ψ) = −1 − a Σμ²(φ) − b Σμ²(χ) + ψᵀf(x, c) + ε Σ r·ln cosh(σ/ε).
// Its flow ẋ = ∂H_ε/∂ψ = f(x, u), ψ̇ = −∂H_ε/∂x = −∂H/∂x at that u (envelope theorem) keeps H_ε
// constant; H_ε = 0 is the free-final-time condition. As ε → 0 the control tends to bang-singular.
// The state of the flow is z = (x, ψ), 2n values. Holds scratch: one object per thread.
#include <Eigen/Dense>
#include <vector>

#include "ocp_group/problem/group.hpp"

namespace ocp_group {

class SmoothedHamiltonian {
 public:
  // Throws std::invalid_argument if a robot's model is not control-affine or ε ≤ 0.
  SmoothedHamiltonian(const Group& group, double a, double b, double epsilon);

  const Group& group() const { return *group_; }
  int state_size() const { return n_; }
  int control_size() const { return m_; }

  // σ = Bᵀψ (for the differential drive ½(W ± ψ_θ)) and the smoothed control u at z = (x, ψ).
  void control(const double* z, double* u, double* sigma) const;
  double value(const double* z) const;
  // dz = (f(x, u), −∂H/∂x).
  void flow(const double* z, double* dz) const;
  // dz and its Jacobian ∂dz/∂z (2n × 2n).
  void flow_jacobian(const double* z, double* dz, Eigen::MatrixXd& jacobian) const;
  // ∂H_ε/∂z = (∂H/∂x, f(x, u)).
  void gradient(const double* z, double* grad) const;
  // a Σμ²(φ) and b Σμ²(χ) at x.
  void penalty_integrands(const double* x, double* obstacle, double* collision) const;

 private:
  // hess += ∂²(a Σμ²φ + b Σμ²χ)/∂x² (it jumps where a μ turns on: the penalties are C¹ only).
  void penalty_hessian(const double* x, Eigen::MatrixXd& hess) const;

  const Group* group_;
  double a_, b_, epsilon_;
  int n_, m_;
  Eigen::VectorXd centre_, radius_;
  // Scratch, so that the integrators' inner loop does not allocate.
  mutable std::vector<ModelSecondOrder> second_order_;
  mutable std::vector<Eigen::MatrixXd> state_jac_, control_jac_;
  mutable Eigen::VectorXd u_, sigma_, gain_;
  mutable Eigen::MatrixXd control_gain_, costate_gain_, penalty_hessian_;
};

}  // namespace ocp_group
