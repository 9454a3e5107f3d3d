#pragma once
// The third stage of the hybrid solve: the refined NLP solution, with its costates from the NLP's
// multipliers (ψ(t_{k+1}) = λ_k, von Stryk–Bulirsch), is converged by indirect multiple shooting
// into an extremal of the smoothed penalty Hamiltonian (indirect_shooting.hpp), replayed by CVODE
// and compared with the NLP's solution.
#include <string>

#include "ocp_group/extremal/indirect_shooting.hpp"
#include "ocp_group/refinement/refinement_stage.hpp"

namespace ocp_group {

struct ExtremalReport {
  bool ran = false;
  IndirectShootingSettings settings;
  IndirectShootingResult result;
  Verification verification;   // CVODE replay of the extremal's controls
  double nlp_J = 0.0;          // the refined NLP's J, for the comparison
  double max_state_distance = 0.0;  // max over the NLP's nodes of ‖x_NLP(t_k) − x_extremal(t_k)‖
  // Where the extremal's σ is outside the singular band, the share of the NLP's interval controls on
  // the same side of their box's centre as σ says (1: the NLP's bang arcs are the extremal's).
  double sign_agreement = 0.0;
  int bang_samples = 0;
  double seconds = 0.0;
  std::string message;
  bool converged() const;  // Newton converged and the replay agrees
};

// The costate guess of an NLP solution: times and states of its nodes, ψ(t_{k+1}) = λ_k of the
// defect X_{k+1} − Φ(X_k, U_k) = 0, and ψ(0) = ψ(t_1).
ExtremalGuess extremal_guess(const ShootingTranscription& transcription, const NlpSolution& solution);

// The stage's shooting settings as the problem gives them (refine.extremal_epsilon, _intervals,
// _substeps): the one place their defaults come from, for the command and a library caller alike.
IndirectShootingSettings extremal_settings(const RefineSettings& refine);

// Runs the stage on a (soft-mode) refined start; by default with extremal_settings(problem.refine).
// `stop` (may be empty) is polled at every Newton step and line-search trial: true ends the stage
// with what it has (not converged).
ExtremalReport certify_extremal(const Problem& problem, const StartResult& start,
                                const IndirectShootingSettings& settings, const StopRequest& stop = {});
ExtremalReport certify_extremal(const Problem& problem, const StartResult& start);

// The extremal's samples as trajectory rows [t, x, u, ψ, σ, H_ε] (the indirect method's columns and H_ε).
Trajectory trajectory_of(const IndirectShootingResult& result, int state_size, int control_size);

}  // namespace ocp_group
