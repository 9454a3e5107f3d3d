#pragma once
// The PMP extremal of the penalty problem by indirect multiple shooting: damped Newton with a sparse
// LU on the square system of multiple_shooting.hpp, started from a guess of the states and costates
// (the direct NLP's solution and multipliers). The extremal found is the smoothed one of
// smoothed_hamiltonian.hpp; it tends to the bang-singular extremal as ε → 0.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "ocp_group/problem/group.hpp"
#include "ocp_group/problem/refine_settings.hpp"

namespace ocp_group {

// States and costates at ascending times 0 = t_0 < … ≤ final_time (linearly interpolated between them).
// Costates are the maximum principle's for H = −1 − a Σμ²(φ) − b Σμ²(χ) + ψᵀf with u maximising H: the
// cost multiplier is −1, so ψ is not normalised and H = 0 along the optimum. From an NLP with Lagrangian
// J + λᵀg and defects g_k = X_{k+1} − F(X_k, U_k), ψ(t_{k+1}) = +λ_k.
struct ExtremalGuess {
  std::vector<double> times;
  std::vector<Eigen::VectorXd> states;    // stacked group state, n each
  std::vector<Eigen::VectorXd> costates;  // n each
  double final_time = 0.0;
};

struct IndirectShootingSettings {
  double epsilon = kExtremalEpsilon;  // smoothing of the control law
  int intervals = kExtremalIntervals;  // M shooting arcs on a uniform grid in s = t/t_f
  int substeps = kExtremalSubsteps;    // RK4 steps per arc (problem/refine_settings.hpp says why)
  int max_iterations = 50;     // Newton iterations
  double tolerance = 1e-10;    // on the residual's max-norm
  double singular_band = 1e-2; // |σ| below this counts as a singular (not bang) stretch in the report

  bool IsValid(std::string* why) const;
};

struct ExtremalSample {
  double t = 0.0;
  Eigen::VectorXd x, u, psi;
  Eigen::VectorXd sigma;  // ∂H/∂u, without the search's switching gain: ½(W ± ψ_θ) for the differential drive
  double hamiltonian = 0.0;  // H_ε
};

struct IndirectShootingResult {
  bool converged = false;
  int iterations = 0;
  double initial_residual_norm = 0.0;  // at the guess: how far it is from an extremal
  double residual_norm = 0.0;          // max-norm of the shooting residual at the end
  double final_time = 0.0;
  std::vector<Eigen::VectorXd> node_states, node_costates;  // at t_k = k·t_f/M, k = 0 … M
  std::vector<ExtremalSample> trajectory;  // every RK4 substep, arc by arc
  double obstacle_penalty = 0.0;   // a∫Σμ²(φ) dt
  double collision_penalty = 0.0;  // b∫Σμ²(χ) dt
  double objective = 0.0;          // J = t_f + both penalties
  double hamiltonian_drift = 0.0;  // max − min of H_ε over the trajectory
  // Share of samples where some |σ_i| < singular_band, and samples outside the band where u_i is not
  // on the bang side of σ_i by at least r·tanh(band/ε) (zero for the smoothed law up to rounding).
  double singular_fraction = 0.0;
  int sign_violations = 0;
  std::string message;
};

// `stop` (may be empty) is polled before every Newton step and line-search trial; true ends the
// iteration there (converged stays false, message "stopped").
IndirectShootingResult solve_indirect_shooting(const Group& group, double a, double b, const ExtremalGuess& guess,
                                               const IndirectShootingSettings& settings,
                                               const StopRequest& stop = {});

// A converged (or any) result as the guess for another solve: continuation in ε, M or the problem.
ExtremalGuess guess_from(const IndirectShootingResult& result);

}  // namespace ocp_group
