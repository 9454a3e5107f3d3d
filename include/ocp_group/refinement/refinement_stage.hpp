#pragma once
// The hybrid solve's second stage: the best search vector of each of several route classes is
// turned into a trajectory, converged by the NLP (refinement.hpp) and checked by the independent
// simulation; the best verified start wins.
#include <functional>
#include <string>
#include <vector>

#include "ocp_group/refinement/geometric_starts.hpp"
#include "ocp_group/refinement/nlp_solver.hpp"
#include "ocp_group/search/route_class.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "ocp_group/evaluation/verification.hpp"
#include "ocp_group/support/task_runner.hpp"

namespace ocp_group {

struct StartResult {
  NlpSolution screen;      // the solve on the coarse screening grid (status kNotRun without one)
  bool finalist = false;       // converged on the full grid too (nlp, verification, trajectory below)
  NlpSolution nlp;
  TranscriptionSettings transcription;  // of the final solve
  Verification verification;   // CVODE replay of the NLP's controls
  bool reached = false;        // the replay reaches the targets (IPOPT converged or stopped at a limit)
  bool feasible = false;       // reached, and the constraints kept (soft: within the tolerance)
  double estimate = 0.0;       // the guess's own soft J (start_estimate): how starts are ranked
  int rank = 0;                // its place in that ranking (0: screened first)
  Trajectory trajectory;       // the NLP's nodes [t, X_k, U_k]
  // Hard mode (hard_refinement.hpp): the solves that made the replay keep the constraints.
  int hard_rounds = 0;          // full-grid solves after the first (check points added, or a margin)
  int check_points = 0;         // extra check points of the final solve
  int restoration_failures = 0; // hard solves that ended in IPOPT's restoration failure
  double hard_seconds = 0.0;    // the hard solves' time (coarse and full grid)
  // Hard mode's mesh refinement (hard_refinement.hpp): the solves on split grids, and the final grid's
  // intervals (transcription.intervals; the full grid's when no interval was split).
  int mesh_rounds = 0;
  double mesh_seconds = 0.0;
};

struct RefinementReport {
  bool ran = false;
  ConstraintMode mode = ConstraintMode::kSoft;
  int intervals = 0;
  int screen_intervals = 0;  // 0: no screening (every start solved on the full grid)
  int routes_seen = 0;  // route classes the search's archive held
  int processes = 1;    // worker processes the NLP solves ran in (RefineSettings::processes)
  int ranks = 1;        // MPI ranks they were spread over (TaskRunner::ranks; 1: this process alone)
  int screened = 0;     // starts screened (best estimate first)
  std::string screening_stop;  // why the screening ended where it did
  double screen_seconds = 0.0, converge_seconds = 0.0;
  std::vector<StartResult> starts;
  int winner = -1;      // index into starts: the best feasible, else the best reached; −1: none reached
  // Soft mode's fallback (hard_refinement.hpp): the soft winner broke the tolerance and the hard
  // problem was solved from it (the last start); soft_winner is the soft one's index.
  // fallback_weight_factor > 0: the hard problem did not keep the constraints, and the winner is the
  // soft problem's solution with a, b times this (weighted_fallback.hpp).
  // fallback_tried: the fallback ran (its solves are the last starts), whether or not it kept them.
  bool hard_fallback = false;
  int soft_winner = -1;
  double fallback_weight_factor = 0.0;
  bool fallback_tried = false;
  double seconds = 0.0;
};

// The search's archive entries replayed into their trajectories.
std::vector<StartGuess> candidates_from_archive(const ShootingEvaluator& evaluator,
                                                        const std::vector<RouteArchive::Entry>& entries);
// The Evaluation of a result that reaches its targets exactly (an NLP or extremal solution): t_f, the
// penalty integrals, F = P_φ + P_χ, J = t_f + F and the objective the problem minimises.
Evaluation reached_evaluation(const Problem& problem, double t_f, double p_phi, double p_chi);

// An NLP solution of `ts` with its CVODE replay and what that shows: reached (the targets within
// ε), feasible (soft: the constraints within the problem's tolerance; hard: kept), J under
// `problem`'s own weights.
StartResult verified_start(const Problem& problem, const TranscriptionSettings& ts, NlpSolution nlp);

// The Hessian pair blocks every soft solve of the refinement keeps: those of the robots that come
// within reach of each other around z (ShootingTranscription::couple_only_near).
void couple_near(ShootingTranscription& transcription, const Eigen::VectorXd& z);

// Column names of a [t, x, u] trajectory row after t: "<robot>_<state>", then "<robot>_<control>".
std::vector<std::string> state_control_columns(const Group& group);

// The screening grid's intervals: RefineSettings::screen_intervals if set; otherwise a quarter of
// the full grid (at least 10), or more when the layout's smallest feature (an obstacle radius, d/2)
// needs it, so that a robot's RK4 step on the coarse grid stays within half that feature; half the
// full grid where that rule asks for all of it or more (measured to rank the routes still).
int screening_intervals(const Problem& problem, const RefineSettings& settings);

// A start's rank before any solve: its guess's duration plus c·Σδ of its last state. The penalties
// along the guess are left out on purpose: the NLP removes them in a few iterations, while a route
// that misses its targets or takes long stays slow to converge and rarely wins (measured on the
// eight-robot circle: the guesses' penalty integrals ranked the search's classes, which screened at
// J = 3.3–4.0 in 270–500 iterations, before the geometric starts, which screened at 2.25–2.7 in
// 60–120). Infinite for an empty guess.
double start_estimate(const Problem& problem, const Trajectory& guess);

// Progress of the stage, a line at a time (each screened start, each finalist).
using RefineProgress = std::function<void(const std::string& line)>;
// A duration as the progress lines give it ("0.31 s", "44.5 s").
std::string seconds_text(double seconds);

// Ranks the candidates by start_estimate, screens them in that order on a coarse grid
// (RefineSettings::screen_intervals; at most screen_limit of them), converges the best few
// (RefineSettings::finalists) on the full grid, each from its coarse solution, verifies them by the
// independent simulation and picks the best feasible one. A finalist that fails makes room for the
// next-best screened start. The solves run through `tasks`; without one, with settings.processes > 1
// in that many forked worker processes (support/process_pool.hpp). The result depends on neither.
// Every caller sharing one runner (the ranks of search/mpi_tasks.hpp) must pass the same inputs:
// each then takes the same decisions, and returns the same report up to a stop.
RefinementReport refine_candidates(const Problem& problem, const std::vector<StartGuess>& candidates,
                                   const RefineSettings& settings, const StopRequest& stop = {},
                                   const RefineProgress& progress = {}, TaskRunner* tasks = nullptr);

// The candidates as bytes and back (support/process_pool.hpp's ByteWriter): how the ranks of an
// MPI job get rank 0's starts, bit for bit.
std::string start_guesses_to_bytes(const std::vector<StartGuess>& guesses);
std::vector<StartGuess> start_guesses_from_bytes(const std::string& bytes);

}  // namespace ocp_group
