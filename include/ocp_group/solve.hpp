#pragma once
// One run of a method on a problem: search (or evaluate a given vector), record the trajectory,
// verify independently. This is what the ocp_group command does for each run.
#include <Eigen/Dense>
#include <functional>
#include <string>

#include "ocp_group/optimizer/modified_soma.hpp"
#include "ocp_group/problem/problem.hpp"
#include "ocp_group/extremal/extremal_stage.hpp"
#include "ocp_group/search/island_report.hpp"
#include "ocp_group/search/island_search.hpp"
#include "ocp_group/refinement/refinement_stage.hpp"
#include "ocp_group/evaluation/verification.hpp"
#include "ocp_group/evaluation/replay_verdict.hpp"

namespace ocp_group {

enum class SolutionStatus {
  kLocallyOptimal, // refined: the NLP converged, targets reached, verified, constraints kept
  kSolved,         // targets reached (Σδ < ε), the independent simulation agrees, constraints kept
  kTargetMissed,   // the best vector ends with Σδ ≥ ε
  kConstraintsViolated,  // targets reached, but the verified trajectory breaks a phase constraint
                         // by more than Problem::constraint_tolerance (the message says where)
  kUnverified,     // the independent simulation disagrees with the search, or failed
  kFailed,         // the best vector's own integration failed
};
const char* to_string(SolutionStatus status);

struct Solution {
  Method method = Method::kPmp;
  SolutionStatus status = SolutionStatus::kFailed;
  std::string message;
  bool searched = false;     // false for an evaluation of a given vector
  bool interrupted = false;  // a stage was stopped (by the stop request) before it finished
  std::string interrupted_stage;  // which: "search", "refinement" or "extremal" ("" when none)
  Eigen::VectorXd q;
  std::vector<std::string> parameter_names;
  std::vector<std::string> trajectory_columns;
  Evaluation evaluation;
  Trajectory trajectory;
  Verification verification;
  SomaResult search;
  RefinementReport refinement;  // ran only for searches with problem.refine.enabled
  bool refined = false;         // the result is the refinement's winner, not the search's best
  ExtremalReport extremal;      // the PMP stage after the refinement (refine.extremal)
  bool extremal_adopted = false;  // the result is that extremal
  IslandReport islands;           // the search ran as MPI islands (mpi_islands.hpp)
  // Stage results not adopted because their replay was worse than what they would replace, each
  // "<stage>: <why>" (replay_verdict.hpp).
  std::vector<std::string> rejected;
  long long failed_evaluations = 0;
  double wall_seconds = 0.0;

  std::string BriefReport() const;
  std::string FullReport() const;
};

// The method's generations come from the problem (pmp.generations or direct.generations). With
// problem.refine.enabled the search keeps the best vector of every route class it meets, and the
// best problem.refine.starts of them are refined by the NLP; `stop` (may be null) ends the NLP early.
// With `islands` the search is one island of several (island_search.hpp): island 0 refines the best
// of every island and returns the whole solution; another island returns after the search with
// only its own search in `search`, having first run the refinement's solves beside island 0 when
// islands->refinement_tasks() spreads them (island 0's report alone is the result).
// `refine_progress` receives the refinement stage's lines (each screened start, each finalist).
Solution solve(const Problem& problem, Method method, const SomaProgress& progress = {},
               const StopRequest& stop = {}, IslandSearch* islands = nullptr,
               const RefineProgress& refine_progress = {});
Solution evaluate_vector(const Problem& problem, Method method, const Eigen::VectorXd& q);

}  // namespace ocp_group
