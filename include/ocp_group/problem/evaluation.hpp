#pragma once
// What one evaluation of a search vector returns (SPEC §2), and the optional recorded trajectory.
#include <string>
#include <vector>

namespace ocp_group {

enum class EvaluationStatus {
  kEarlyStop,      // Σδ < ε reached before t_lim
  kTimeLimit,      // integrated to t_lim
  kTooMuchWork,    // CVODE step budget exhausted
  kTooManyEvents,  // more control switches than allowed
  kNonFinite,      // NaN or Inf in the state
  kSolverError,    // any other integrator failure
};
const char* to_string(EvaluationStatus status);
inline bool is_failure(EvaluationStatus s) {
  return s != EvaluationStatus::kEarlyStop && s != EvaluationStatus::kTimeLimit;
}

// The value a failed evaluation gets: large, finite, so a search ranks it last and goes on.
inline constexpr double kFailureValue = 1e6;

struct IntegrationStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long events = 0;  // control switches handled (CVODE roots) or breakpoints passed
};

struct Evaluation {
  EvaluationStatus status = EvaluationStatus::kSolverError;
  double t_f = 0.0;
  double sum_delta = 0.0;  // Σ_j δ_j(t_f)
  double p_phi = 0.0;      // a ∫ Σ μ²(φ)
  double p_chi = 0.0;      // b ∫ Σ μ²(χ)
  double F = 0.0;          // c Σδ + P_φ + P_χ
  double J = 0.0;          // t_f + F
  double objective = kFailureValue;  // what the search minimises (J or F; kFailureValue on failure)
  IntegrationStats stats;
  std::string message;     // set on failure
};

// Samples of a simulated trajectory. Each row is [t, x (n), u (m), psi (n), sigma (m)];
// psi and sigma are present only for the indirect method (has_costates).
struct Trajectory {
  int state_size = 0;
  int control_size = 0;
  bool has_costates = false;
  std::vector<std::vector<double>> rows;

  void clear() { rows.clear(); }
};

}  // namespace ocp_group
