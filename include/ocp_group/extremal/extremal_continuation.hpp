#pragma once
// Continuation (homotopy) of a smoothed extremal along a one-parameter family of problems: from the
// extremal of the problem at λ = 0, step λ towards 1, each solve started from the last converged
// extremal; a failed step is halved, a successful one grows. The family may vary the group (targets,
// obstacles, distances), the penalty weights or the settings (ε, M, substeps).
#include <functional>
#include <string>
#include <vector>

#include "ocp_group/extremal/indirect_shooting.hpp"

namespace ocp_group {

struct ShootingProblem {
  Group group;
  double a = 0.0;
  double b = 0.0;
  IndirectShootingSettings settings;
};

struct ContinuationSettings {
  double initial_step = 0.1;
  double min_step = 1e-3;  // give up when a step this small fails
  double growth = 1.5;     // step factor after a success

  bool IsValid(std::string* why) const;
};

struct ContinuationResult {
  bool converged = false;  // reached λ = 1 with a converged extremal
  double reached = 0.0;    // the last λ with a converged extremal
  int solves = 0;
  int newton_iterations = 0;  // over all solves
  IndirectShootingResult extremal;  // at `reached` (or the failed first solve)
  std::string message;
};

// Solves family(0) from guess, then follows λ to 1.
ContinuationResult continue_extremal(const std::function<ShootingProblem(double)>& family, const ExtremalGuess& guess,
                                     const ContinuationSettings& settings = {});

}  // namespace ocp_group
