#pragma once
// What a verified replay shows, judged by one table of tolerances for every stage and mode: the
// status of a result comes from here alone, and a stage's result replaces another's only if its
// replay is at least as good (replay_at_least_as_good).
#include <string>
#include <vector>

#include "ocp_group/evaluation/verification.hpp"
#include "ocp_group/problem/problem.hpp"
#include "ocp_group/problem/refine_settings.hpp"

namespace ocp_group {

// The one tolerance table.
struct ReplayTolerances {
  double epsilon = 0.0;  // targets reached: Σδ(t_f) < ε (the problem's cost.epsilon)
  // Allowed relative excursion of a phase constraint (of r_i, of d): soft mode trades clearance for
  // time by its weights within the problem's constraint_tolerance; hard mode promises φ ≤ 0, χ ≤ 0,
  // so only an absolute 1e-5 is allowed (kHardClearanceTolerance).
  double constraint_relative = 0.0;
  double constraint_absolute = 0.0;  // hard mode: a cut up to this length still counts as kept
  // A stage's verified J may exceed what it replaces by this share of |J| and still be adopted: the
  // replays' accuracy (CVODE at rtol 1e-10 of controls held or interpolated between samples), far
  // below any difference a method makes (the extremal of the paper's problem lies 6e-5 above the NLP).
  double J_relative = 1e-3;
};
// Hard mode: φ ≤ 0 and χ ≤ 0 in continuous time, to the replay's accuracy: a verified clearance of
// −1e-5 at most, beyond the radii and beyond d (the refinement's check points keep it there).
inline constexpr double kHardClearanceTolerance = 1e-5;
ReplayTolerances replay_tolerances(const Problem& problem, ConstraintMode mode);

enum class ReplayOutcome { kSound, kUnverified, kConstraintsViolated, kTargetMissed, kNotSimulated };

struct ReplayVerdict {
  ReplayOutcome outcome = ReplayOutcome::kNotSimulated;
  bool simulated = false, reached = false, kept = false, consistent = false;
  double J = 0.0;                       // the replay's J
  std::vector<std::string> findings;    // every failure, each said in words
  std::string describe() const;         // the findings joined by "; " ("" when sound)
  // Lower is better: not simulated, targets missed, constraints broken, disagreeing, sound.
  int rank() const;
};

// Judges `v` by the table; sets v.constraints.tolerance to the table's so that what summary.yaml
// says (kept, violated) is what the status says.
ReplayVerdict judge_replay(const Problem& problem, ConstraintMode mode, Verification& v);

// Whether `candidate` may replace `incumbent`: a rank at least as good and, at the same rank, a J not
// worse by more than the table's J_relative. `why` (may be null) says why not.
bool replay_at_least_as_good(const ReplayVerdict& candidate, const ReplayVerdict& incumbent,
                             const ReplayTolerances& table, std::string* why);

}  // namespace ocp_group
