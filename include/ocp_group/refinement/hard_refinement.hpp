#pragma once
// Hard constraints kept in continuous time (issue 22). The transcription checks φ ≤ 0 and χ ≤ 0 at
// the nodes and interval midpoints only; between them a trajectory that follows a boundary dips by
// its chord's sagitta. Instead of a blanket margin, the replay's minimum of every constraint over
// every interval is found, and where it dips the transcription gets extra check points (one row
// per point and constraint, only there), and the start is solved again warm.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "ocp_group/evaluation/replay_verdict.hpp"
#include "ocp_group/refinement/refinement_stage.hpp"

namespace ocp_group {

// kHardClearanceTolerance (evaluation/replay_verdict.hpp, the one tolerance table) is the verified
// clearance a hard solution must keep.

// One constraint's deepest point in one interval of a replay, where it is below its bound.
struct IntervalDip {
  int interval = 0;
  int constraint = 0;       // numbered as CheckPoint::constraint
  double t = 0.0;           // the time of the minimum
  double fraction = 0.0;    // of the interval
  double violation = 0.0;   // required distance − distance (> 0)
};

// Every (interval, constraint) whose minimum over the replay's samples (rows [t, x, …]) on the grid
// of `intervals` intervals over [0, t_f] lies more than `threshold` below its bound (radius or d,
// plus `margin`), its minimum refined by a parabola through the neighbouring samples.
// `fractions`: the grid's interval shares (TranscriptionSettings::interval_fractions; empty: uniform).
std::vector<IntervalDip> interval_dips(const Problem& problem, const Trajectory& replay, int intervals, double t_f,
                                       double margin, double threshold, const std::vector<double>& fractions = {});

// The largest violation of the problem's constraints (margin 0) in a verification: 0 when kept.
double hard_violation(const Problem& problem, const Verification& v);

// `current` with the constraint of each of `near` checked in its interval and the two beside it at
// the fractions i/(2·density) (the midpoint is checked already); sorted, each point once.
std::vector<CheckPoint> densified(const std::vector<CheckPoint>& current, const std::vector<IntervalDip>& near,
                                  int density, int intervals);

// The soft solution zc of `coarse` converged with the hard constraints on the same grid (a short
// warm solve), so the full grid starts inside the hard problem's basin; zc itself if that fails.
// `seconds` and `restoration_failures` (may be null) accumulate its cost.
Eigen::VectorXd hard_coarse_start(const Problem& problem, const ShootingTranscription& coarse, const Eigen::VectorXd& zc,
                                  const HardOptions& options, WorkerPool* pool, const StopRequest& stop,
                                  double* seconds = nullptr, int* restoration_failures = nullptr);

// The hard rows' working set (TranscriptionSettings::point_constraints). A point of a group has
// robots·obstacles + pairs constraints (8 robots past 6 obstacles: 76), and IPOPT gives every
// inequality row a slack and a multiplier in its linear system, but at a point only the robots
// near an obstacle or each other can touch. Groups with at least 10 constraints a point
// (uses_working_set; the paper's problem has 5) solve their hard problems on a working set: at each
// node and midpoint the constraints whose distance at the start is below 3 times the required
// one (a radius or d, plus the margin); a constraint left out that comes within twice the
// required distance at the solution joins, and the solve goes on hot from there (3 solves at most).
// The replay checks every constraint whatever the set.
bool uses_working_set(const Problem& problem);

// `kept` (empty, or one list per point) with every constraint whose distance at z is below
// (1 + reach)·required added, per point of ts's grid (ConstraintRows' order), each list increasing.
std::vector<std::vector<int>> hard_working_set(const Problem& problem, const TranscriptionSettings& ts,
                                               const Eigen::VectorXd& z, double reach,
                                               const std::vector<std::vector<int>>& kept);

// One hard solve of `ts` from z0 on its working set (ts's own, or one chosen at z0 when it has
// none; every row for a small group), grown while the solution comes near a constraint it left
// out; `ts` ends as the settings of the last solve. `from` and `duals` (may be null): the solve z0
// comes from and its multipliers, carried to ts's grid (dual_start.hpp). `prepare` (may be empty)
// is called on every solve's transcription with its start (the refinement stage's pair coupling).
// The iterations and seconds are every solve's, and they share options.max_seconds; the set grows
// only after a converged solve. The solution's point_constraints are ts's.
using PrepareTranscription = std::function<void(ShootingTranscription&, const Eigen::VectorXd&)>;
NlpSolution solve_on_working_set(const Problem& problem, TranscriptionSettings& ts, const Eigen::VectorXd& z0,
                                 const NlpOptions& options, WorkerPool* pool, const StopRequest& stop, StartKind kind,
                                 const ShootingTranscription* from = nullptr, const NlpDuals* duals = nullptr,
                                 const PrepareTranscription& prepare = {});

// Mesh refinement of a verified hard solve `out`: at most options.mesh_rounds rounds, each
// splitting into quarters the intervals where a constraint row is within 1e-4·r² of its bound (a
// node marks both intervals beside it) or a control component jumps by more than a tenth of its
// range (both intervals), the solution prolonged onto the split grid (the same controls in every
// part, the new nodes integrated) and solved again hot; until a round moves t_f by less than 1e-4
// (relative), no interval is marked, the grid would pass 4× the full grid's intervals, or a solve
// does not reach the targets (the last one that did is kept). out.mesh_rounds counts the solves;
// `restoration_failures` (may be null) the ones that ended in IPOPT's restoration failure.
StartResult refine_mesh(const Problem& problem, const StartGuess& candidate, StartResult out,
                        const HardOptions& options, WorkerPool* pool, const StopRequest& stop,
                        int* restoration_failures = nullptr, const RefineProgress& progress = {});

// A verified full-grid hard solve `out`, its mesh refined first (refine_mesh; on a refined mesh a
// dip becomes a margin at once, without check-point rounds, while margin_rounds > 0), made to keep the constraints in continuous time: while its
// replay dips, check points are added where it dips and the start is solved again from where it
// ended: first every constraint near its bound at 4 times the density, then the ones still
// dipping at 16 times; a dip left after them becomes a margin of 1.1× the dip (at most
// `margin_rounds` more solves). `feasible` then means every verified clearance ≥ −1e-5.
StartResult tighten_hard(const Problem& problem, const StartGuess& candidate, StartResult out,
                         const HardOptions& options, WorkerPool* pool, const StopRequest& stop,
                         const RefineProgress& progress = {});

}  // namespace ocp_group

namespace ocp_group {

// The soft start hard_from_soft goes on from (−1: none): the winner when it breaks the tolerance;
// when the winner keeps the constraints, the best finalist that reached the targets, broke the
// tolerance and has a J more than 1 % lower (adopted only if its hard solution beats the winner).
int fallback_start(const RefinementReport& report);

// The default run's way to a trajectory that keeps the constraints: when the soft winner of
// `report` breaks the problem's constraint tolerance, or a better finalist does (fallback_start),
// and RefineSettings::hard_fallback is on, the hard problem is solved on its grid from that
// solution, made to keep the constraints in continuous time (tighten_hard), and appended to
// report.starts; when it keeps them (and beats a winner that kept them) it becomes the winner
// (report.hard_fallback, report.soft_winner). Returns whether the hard problem was tried. Each solve
// is a line of `progress`.
bool hard_from_soft(const Problem& problem, RefinementReport& report, const StopRequest& stop = {},
                    const RefineProgress& progress = {});

}  // namespace ocp_group
