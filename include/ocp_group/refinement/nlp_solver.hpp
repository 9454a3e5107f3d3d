#pragma once
// The refinement stage: a trajectory found by the search (any method) is converged by IPOPT on the
// multiple-shooting transcription (shooting_transcription.hpp). The search chooses the route (which
// side of each obstacle, who yields); the NLP converges inside it.
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/refinement/nlp_status.hpp"
#include "ocp_group/refinement/transcription.hpp"

namespace ocp_group {

// A starting guess: samples of a trajectory, [t, x (n), u (m), …] as in Trajectory::rows.
// t_f is the last sample's time.
Eigen::VectorXd guess_from_trajectory(const ShootingTranscription& transcription, const Trajectory& trajectory);

// A coarse solution zc on a finer grid (fine.intervals() a multiple of coarse.intervals()): the same
// controls, the coarse nodes kept, the nodes between them by integrating the controls on the fine
// grid, so the guess's defects are the two grids' integration differences only. Other ratios fall
// back to guess_from_trajectory.
Eigen::VectorXd prolong(const ShootingTranscription& coarse, const Eigen::VectorXd& zc, const ShootingTranscription& fine);

// A coarse solution zc on a grid whose nodes include every node of the coarse one (intervals split,
// uniform or not, the mesh refinement's): the same controls in each part of a coarse interval, the
// coarse nodes kept, the new nodes by integrating the controls. Other grids fall back to
// guess_from_trajectory.
Eigen::VectorXd prolong_split(const ShootingTranscription& coarse, const Eigen::VectorXd& zc,
                              const ShootingTranscription& fine);

// IPOPT's multipliers at a solution: λ of the constraint rows (in g's order) and z_L, z_U of the
// variables' bounds (in z's order). Given to a solve, they start IPOPT from this dual point too
// (dual_start.hpp carries them to another grid).
struct NlpDuals {
  Eigen::VectorXd constraints, lower, upper;
  bool fits(const ShootingTranscription& tr) const {
    return constraints.size() == tr.constraint_count() && lower.size() == tr.variable_count() &&
           upper.size() == tr.variable_count();
  }
};

struct NlpSolution {
  std::string route;          // the route class of the start (route_class.hpp)
  double search_value = 0.0;  // the search's objective for this start
  NlpStatus status = NlpStatus::kNotRun;
  int iterations = 0;
  double seconds = 0.0;
  double margin = 0.0;        // hard mode: the margin of the final solve
  // The NLP's values at its solution (discretised): t_f, the penalty integrals and J = t_f + penalties.
  double t_f = 0.0, p_phi = 0.0, p_chi = 0.0, J = 0.0;
  double constraint_violation = 0.0;  // max |defect| or bound violation at the solution
  Eigen::VectorXd z;                  // the NLP variables (layout: ShootingTranscription)
  NlpDuals duals;                     // IPOPT's multipliers at z
  // Hard mode: the working set the solve ran on (TranscriptionSettings::point_constraints; empty:
  // every row), which its multipliers' rows follow.
  std::vector<std::vector<int>> point_constraints;
  std::string message;
  // IPOPT reported a (locally) optimal point: optimal, or acceptable (its status says which).
  bool converged() const { return status == NlpStatus::kOptimal || status == NlpStatus::kAcceptable; }
};

// An NlpSolution as bytes and back (for a solve run in a worker process, support/process_pool.hpp).
std::string to_bytes(const NlpSolution& solution);
NlpSolution nlp_solution_from_bytes(const std::string& bytes);

// How far z0 is from a solution. A cold start lets IPOPT choose its barrier parameter (adaptive);
// a warm start (z0 a solution of a nearby problem: a coarser grid, a smaller margin) starts the
// barrier small and decreases it monotonically, so the first iterations do not push the point
// back into the interior, away from the constraints it already touches, and then spend a hundred
// iterations coming back (measured on the hard problem: 230 iterations cold, 33–60 warm).
// A hot start starts the barrier smaller still, at 1e-6: z0 the solution of the same grid's soft
// problem (the hard fallback), of a finer mesh's prolongation, or of a coarse hard grid where a
// point has many rows (the refinement stage's rule: there a barrier of 1e-3 over thousands of rows
// inflates t_f first). A resumed start (with the last solve's multipliers; hot without them)
// starts the barrier where that solve ended, 1e-9: z0 the solution of the same grid with a few more
// check points or a margin of 1e-5 more (hard_refinement.hpp's rounds). From 1e-6 such a round
// first climbed to the barrier's optimum (t_f 1e-3 up on an eight-robot field) and took 30 more
// iterations to come back: 46–54 iterations a round, against 2–26 resumed.
enum class StartKind { kCold, kWarm, kHot, kResume };

// Whether the transcription's NLP keeps the documented bounds (support/work_limits.hpp: dimension
// and nonzeros); solve_transcription refuses one that does not (NlpStatus::kTooLarge).
bool nlp_within_limits(const ShootingTranscription& transcription, std::string* why);

// Solves the NLP from z0. `stop` (may be null) is polled every iteration: true ends the solve.
// IPOPT's linear solver (MUMPS) is not thread-safe, so concurrent calls are serialised inside.
// `duals` (may be null; ignored unless they fit the transcription) start the multipliers too: the
// point is then taken as it is, pushed off its bounds by no more than 1e-6.
NlpSolution solve_transcription(const ShootingTranscription& transcription, const Eigen::VectorXd& z0,
                                    const NlpOptions& options, const StopRequest& stop = {},
                                    StartKind kind = StartKind::kCold, const NlpDuals* duals = nullptr);

// The group's piecewise-constant controls of a solution z as a trajectory to replay: one row
// [t_k, X_k, U_k] per node (the last node repeats the last control).
Trajectory trajectory_of(const ShootingTranscription& transcription, const Eigen::VectorXd& z);

}  // namespace ocp_group
