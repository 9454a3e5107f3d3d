#pragma once
// Independent check of a result: the controls the method produced are applied to the state
// equations alone (no costates, no search integrator) and integrated by CVODE at rtol 1e-10, with
// dense samples for the clearances. For PMP the control is the search trajectory's, held between
// its samples (exact at CVODE's switch events); for the direct method it is the node function.
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ocp_group/evaluation/controlled_state_system.hpp"
#include "ocp_group/evaluation/constraint_check.hpp"
#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"

namespace ocp_group {

struct VerificationSettings {
  double rtol = 1e-10;
  double atol = 1e-12;
  double sample_dt = 1e-3;
  // Differences between search and verified values above these are reported as discrepancies.
  double tolerance_J = 1e-2;
  double tolerance_t_f = 1e-2;
  double tolerance_sum_delta = 1e-2;
};

struct Verification {
  bool simulated = false;  // false if the check itself could not integrate
  std::string message;
  double t_f = 0.0;
  double terminal_error = 0.0;  // Σδ at t_f
  double p_phi = 0.0, p_chi = 0.0, F = 0.0, J = 0.0;
  double min_obstacle_clearance = std::numeric_limits<double>::infinity();  // < 0: penetration
  double min_robot_distance = std::numeric_limits<double>::infinity();      // compare with d
  double hamiltonian_drift = std::numeric_limits<double>::quiet_NaN();      // PMP only: max H − min H
  ConstraintCheck constraints;  // on the dense samples, with the problem's constraint_tolerance
  // The replay runs to the solution's own t_f; where Σδ first falls below ε on the early-stop grid
  // before that, the reading there (t and J) is reported apart (NaN: no earlier stop).
  double early_stop_t = std::numeric_limits<double>::quiet_NaN();
  double early_stop_J = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> discrepancies;
  Trajectory trajectory;  // [t, x, u] at the dense samples
  bool consistent() const { return simulated && discrepancies.empty(); }
};

// The controls of a recorded trajectory (rows [t, x, u, …]), each held until the next row.
std::unique_ptr<HeldControl> recorded_controls(const Trajectory& trajectory);

// Replays `control` on the state equations from the initial state to exactly search.t_f and
// compares t_f, Σδ and J with `search`; an earlier stop at Σδ < ε is reported apart (early_stop_*).
Verification verify_controls(const Problem& problem, const ControlSignal& control, const Evaluation& search,
                             const VerificationSettings& settings = {});

// `search_trajectory` is the trajectory the evaluator recorded for q.
Verification verify(const ShootingEvaluator& evaluator, std::span<const double> q, const Evaluation& search,
                    const Trajectory& search_trajectory, const VerificationSettings& settings = {});

}  // namespace ocp_group
