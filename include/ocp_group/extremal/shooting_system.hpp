#pragma once
// The indirect multiple-shooting system of the smoothed extremal (smoothed_hamiltonian.hpp), in scaled
// time s ∈ [0, 1], t = s·t_f, dz/ds = t_f·F(z), z = (x, ψ). Nodes s_k = k/M, k = 0 … M.
//   Unknowns  w = [ψ(0) | z_1 | … | z_{M−1} | t_f]                       (n + 2n(M−1) + 1 values)
//   Residual  r = [Φ(z_0) − z_1 | … | Φ(z_{M−2}) − z_{M−1} | x-part of Φ(z_{M−1}) − x_f | H_ε(Φ(z_{M−1}))]
// with z_0 = (x_0, ψ(0)) and Φ one arc of RK4 with a fixed number of substeps: a square system.
// The Jacobian differentiates that same RK4 map (the variational equations stepped through the same
// stages), so it is the exact derivative of the residual Newton sees.
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <vector>

#include "ocp_group/extremal/smoothed_hamiltonian.hpp"

namespace ocp_group {

// One integrated arc: z at every substep (the first is the arc's start) and the penalty integrals
// a∫Σμ²φ dt and b∫Σμ²χ dt over it, by the same RK4 stages.
struct ArcSamples {
  std::vector<Eigen::VectorXd> z;
  double obstacle_integral = 0.0;
  double collision_integral = 0.0;
};

class MultipleShooting {
 public:
  MultipleShooting(const SmoothedHamiltonian& hamiltonian, int intervals, int substeps);

  int size() const { return n_ + 2 * n_ * (intervals_ - 1) + 1; }
  int intervals() const { return intervals_; }
  const SmoothedHamiltonian& hamiltonian() const { return *h_; }

  // w from node values z_0 … z_{M−1} (of z_0 only ψ is used) and t_f; and back, z_0 = (x_0, ψ(0)).
  Eigen::VectorXd pack(const std::vector<Eigen::VectorXd>& nodes, double final_time) const;
  std::vector<Eigen::VectorXd> unpack(const Eigen::VectorXd& w) const;
  static double final_time(const Eigen::VectorXd& w) { return w[w.size() - 1]; }

  void residual(const Eigen::VectorXd& w, Eigen::VectorXd& r) const;
  // The sparsity pattern does not depend on w (structural zeros are stored), so a sparse LU can
  // analyse it once.
  void residual_jacobian(const Eigen::VectorXd& w, Eigen::VectorXd& r, Eigen::SparseMatrix<double>& jac) const;

  // z ← Φ(z) for one arc at t_f, without sensitivities; records the substeps when samples is not null.
  void integrate_arc(Eigen::VectorXd& z, double final_time, ArcSamples* samples) const;

 private:
  // z ← Φ(z) and Y = ∂Φ/∂[z, t_f] (2n × (2n + 1)).
  void integrate_arc_sensitivity(Eigen::VectorXd& z, double final_time, Eigen::MatrixXd& Y) const;

  const SmoothedHamiltonian* h_;
  int n_;
  int intervals_;
  int substeps_;
  Eigen::VectorXd x0_, xf_;
};

}  // namespace ocp_group
