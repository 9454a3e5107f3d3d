#pragma once
// The hybrid solve's second stage: the best search vector of each of several route classes is
// turned into a trajectory, converged by the NLP (refinement.hpp) and checked by the independent
// simulation; the best verified start wins.
#include <functional>
#include <string>
#include <vector>

#include "ocp_group/refinement/nlp_solver.hpp"
#include "ocp_group/search/route_class.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "ocp_group/evaluation/verification.hpp"

namespace ocp_group {

struct StartResult {
  NlpSolution screen;      // the solve on the coarse screening grid (status "not_run" without one)
  bool finalist = false;       // converged on the full grid too (nlp, verification, trajectory below)
  NlpSolution nlp;
  TranscriptionSettings transcription;  // of the final solve
  Verification verification;   // CVODE replay of the NLP's controls
  bool reached = false;        // IPOPT converged and the replay reaches the targets
  bool feasible = false;       // reached, and the constraints kept (soft: within the tolerance)
  Trajectory trajectory;       // the NLP's nodes [t, X_k, U_k]
  // Hard mode (hard_refinement.hpp): the solves that made the replay keep the constraints.
  int hard_rounds = 0;          // full-grid solves after the first (check points added, or a margin)
  int check_points = 0;         // extra check points of the final solve
  int restoration_failures = 0; // hard solves that ended in IPOPT's restoration failure
  double hard_seconds = 0.0;    // the hard solves' time (coarse and full grid)
};

struct RefinementReport {
  bool ran = false;
  ConstraintMode mode = ConstraintMode::kSoft;
  int intervals = 0;
  int screen_intervals = 0;  // 0: no screening (every start solved on the full grid)
  int routes_seen = 0;  // route classes the search's archive held
  std::vector<StartResult> starts;
  int winner = -1;      // index into starts: the best feasible, else the best reached; −1: none reached
  // Soft mode's fallback (hard_refinement.hpp): the soft winner broke the tolerance and the hard
  // problem was solved from it (the last start); soft_winner is the soft one's index.
  bool hard_fallback = false;
  int soft_winner = -1;
  double seconds = 0.0;
};

// Where a refinement starts: a trajectory (rows [t, x, u, …]) and where it came from.
struct StartGuess {
  std::string route;          // the route class, or the name of a geometric start
  double search_value = 0.0;  // the search's objective for it (NaN for a geometric start)
  Trajectory trajectory;
};

// The search's archive entries replayed into their trajectories.
std::vector<StartGuess> candidates_from_archive(const ShootingEvaluator& evaluator,
                                                        const std::vector<RouteArchive::Entry>& entries);
// Geometric starts that need no search: every robot on the straight line from its initial to its
// target position, over the time t_f, bent aside by half the robots' distance d mid-way, all to
// their left ("keep left") or all to their right ("keep right"): the two ways a group can pass
// through itself without a collision, for any number of robots. States come from the models'
// path_state (headings along the travel), controls from a least-squares fit of each sample step.
// With `priorities`, a group also gets one start per robot ("priority_<name>"): that robot drives
// straight through in 2/3 of t_f and holds at its target, the others keep left behind it — who
// yields, which the two uniform patterns leave to the NLP.
std::vector<StartGuess> straight_line_candidates(const Problem& problem, double t_f, bool priorities = false);

// The Evaluation of a result that reaches its targets exactly (an NLP or extremal solution): t_f, the
// penalty integrals, F = P_φ + P_χ, J = t_f + F and the objective the problem minimises.
Evaluation reached_evaluation(const Problem& problem, double t_f, double p_phi, double p_chi);

// Column names of a [t, x, u] trajectory row after t: "<robot>_<state>", then "<robot>_<control>".
std::vector<std::string> state_control_columns(const Group& group);

// The screening grid's intervals: RefineSettings::screen_intervals if set; otherwise a quarter of
// the full grid (at least 10), or more when the layout's smallest feature (an obstacle radius, d/2)
// needs it, so that a robot's RK4 step on the coarse grid stays within half that feature.
int screening_intervals(const Problem& problem, const RefineSettings& settings);

// Screens every candidate on a coarse grid (RefineSettings::screen_intervals), converges the best
// few (RefineSettings::finalists) on the full grid, each from its coarse solution, verifies them
// by the independent simulation and picks the best feasible one. A finalist that fails makes room
// for the next-best screened start.
RefinementReport refine_candidates(const Problem& problem, const std::vector<StartGuess>& candidates,
                                   const RefineSettings& settings, const StopRequest& stop = {});

}  // namespace ocp_group
