#include "ocp_group/solve.hpp"

#include "ocp_group/refinement/hard_refinement.hpp"
#include "ocp_group/refinement/rollout_starts.hpp"
#include "ocp_group/refinement/weighted_fallback.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>

#include "ocp_group/search/evaluator_objective.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "ocp_group/problem/time_scale.hpp"
#include "ocp_group/problem/layout_shift.hpp"

namespace ocp_group {

const char* to_string(SolutionStatus status) {
  switch (status) {
    case SolutionStatus::kLocallyOptimal: return "locally_optimal";
    case SolutionStatus::kSolved: return "solved";
    case SolutionStatus::kTargetMissed: return "target_missed";
    case SolutionStatus::kConstraintsViolated: return "constraints_violated";
    case SolutionStatus::kUnverified: return "unverified";
    case SolutionStatus::kFailed: return "failed";
  }
  return "unknown";
}

namespace {

// The constraint mode a result is judged in: the refinement's, or soft for the paper's pure search.
ConstraintMode result_mode(const Problem& p) {
  return p.refine.enabled ? p.refine.transcription.mode : ConstraintMode::kSoft;
}

// The status of the result now in `s`, from its verified replay alone (replay_verdict.hpp): the one
// place a status is set after a replay. `converged`: the stage that made the result converged to
// its optimality tolerance (a sound replay is then locally_optimal, else solved). `what` says which
// stage made it; the message names every finding of the replay.
ReplayVerdict settle_status(const Problem& p, bool converged, const std::string& what, const std::string& success,
                            Solution& s) {
  const ReplayVerdict v = judge_replay(p, result_mode(p), s.verification);
  switch (v.outcome) {
    case ReplayOutcome::kNotSimulated:
    case ReplayOutcome::kUnverified: s.status = SolutionStatus::kUnverified; break;
    case ReplayOutcome::kTargetMissed: s.status = SolutionStatus::kTargetMissed; break;
    case ReplayOutcome::kConstraintsViolated: s.status = SolutionStatus::kConstraintsViolated; break;
    case ReplayOutcome::kSound: s.status = converged ? SolutionStatus::kLocallyOptimal : SolutionStatus::kSolved; break;
  }
  s.message = what.empty() ? std::string() : what + "; ";
  s.message += v.outcome == ReplayOutcome::kSound ? success : v.describe();
  return v;
}

void finish_solution(const ShootingEvaluator& evaluator, Solution& s) {
  auto scratch = evaluator.make_scratch();
  s.evaluation = evaluator.evaluate({s.q.data(), static_cast<std::size_t>(s.q.size())}, *scratch, &s.trajectory);
  s.parameter_names = evaluator.parameter_names();
  s.trajectory_columns = evaluator.trajectory_columns();
  if (is_failure(s.evaluation.status)) {
    s.status = SolutionStatus::kFailed;
    s.message = std::string("integration of the best vector failed: ") + to_string(s.evaluation.status);
    return;
  }
  s.verification = verify(evaluator, {s.q.data(), static_cast<std::size_t>(s.q.size())}, s.evaluation, s.trajectory);
  settle_status(evaluator.problem(), false, "",
                "targets reached; independent simulation agrees; phase constraints kept within tolerance", s);
}

// The search's archive: after every generation, each individual whose value changed is replayed
// into its trajectory and offered to the best-per-route-class archive.
class ArchiveObserver {
 public:
  explicit ArchiveObserver(const ShootingEvaluator& evaluator)
      : evaluator_(evaluator), scratch_(evaluator.make_scratch()) {}
  void operator()(int, const std::vector<Eigen::VectorXd>& population, const std::vector<double>& values) {
    seen_.resize(population.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t j = 0; j < population.size(); ++j) {
      if (values[j] == seen_[j] || !(values[j] < kFailureValue)) continue;
      seen_[j] = values[j];
      trajectory_.clear();
      evaluator_.evaluate({population[j].data(), static_cast<std::size_t>(population[j].size())}, *scratch_,
                          &trajectory_);
      archive_.offer(route_class(evaluator_.problem().group, trajectory_), values[j], population[j]);
    }
  }
  const RouteArchive& archive() const { return archive_; }

 private:
  const ShootingEvaluator& evaluator_;
  std::unique_ptr<EvaluatorScratch> scratch_;
  std::vector<double> seen_;
  Trajectory trajectory_;
  RouteArchive archive_;
};

// The verdict on the result now in `s` (the search's, before any stage replaced it).
ReplayVerdict current_verdict(const Problem& p, const Solution& s) {
  Verification v = s.verification;
  if (s.status == SolutionStatus::kFailed) return {};
  return judge_replay(p, result_mode(p), v);
}

// The refinement's winner becomes the result, if its replay is at least as good as the search's;
// the search's best stays in s.q and s.search.
void adopt_refined(const Problem& problem, Solution& s) {
  const StartResult& w = s.refinement.starts[s.refinement.winner];
  Verification candidate = w.verification;
  const ReplayVerdict mine = judge_replay(problem, result_mode(problem), candidate);
  if (std::string why; !replay_at_least_as_good(mine, current_verdict(problem, s),
                                                replay_tolerances(problem, result_mode(problem)), &why)) {
    s.rejected.push_back("refinement (route " + w.nlp.route + ", " + w.nlp.message + "): " + why);
    s.message += "; the refinement's winner is not adopted: " + why;
    return;
  }
  s.refined = true;
  s.evaluation = reached_evaluation(problem, w.nlp.t_f, w.nlp.p_phi, w.nlp.p_chi);
  s.verification = w.verification;
  s.trajectory = w.verification.trajectory;
  s.trajectory_columns = state_control_columns(problem.group);
  const bool hard = w.transcription.mode == ConstraintMode::kHard;  // the hard fallback's winner too
  std::ostringstream what;
  what << "refined by the NLP (" << to_string(w.transcription.mode) << " constraints, " << w.transcription.intervals
       << " intervals, route " << w.nlp.route << "): " << w.nlp.message;
  if (s.refinement.hard_fallback) {
    const StartResult& soft = s.refinement.starts[s.refinement.soft_winner];
    what << "; the soft optimum (J = " << soft.verification.J << ") broke the tolerance ("
         << soft.verification.constraints.describe(problem.group) << "), so the hard problem was solved from it";
    if (s.refinement.fallback_weight_factor > 0.0)
      what << "; it did not keep the constraints, and the soft problem with the weights a, b times "
           << s.refinement.fallback_weight_factor << " did (its J under the problem's own weights)";
  }
  const ReplayVerdict v =
      settle_status(problem, w.nlp.converged(), what.str(),
                    w.nlp.converged() ? std::string("locally optimal, targets reached") + (hard ? ", clearances kept" : "") +
                                          ", independent simulation agrees"
                                    : "not converged to the tolerance, but targets reached and verified",
                    s);
  if (v.outcome == ReplayOutcome::kConstraintsViolated && !hard && s.refinement.fallback_tried)
    s.message += "; the soft objective trades this clearance for time at the problem's weights a, b, and the default "
                 "run's fallback from it (the hard problem, then the soft problem with a, b up to " +
                 fmt::format("{:g}", *std::rbegin(kFallbackWeightFactors)) +
                 " times) did not keep every constraint either";
  else if (v.outcome == ReplayOutcome::kConstraintsViolated && !hard)
    s.message += "; the soft objective trades this clearance for time at the problem's weights a, b (no start kept "
                 "every constraint): raise them, or ask for --constraints hard";
}

// The converged extremal becomes the result of --method pmp, if its replay is at least as good as
// the NLP's (targets, constraints, J): a PMP extremal of the smoothed penalty Hamiltonian with its
// costates and switching functions.
void adopt_extremal(const Problem& problem, const ShootingEvaluator& evaluator, Solution& s) {
  const ExtremalReport& x = s.extremal;
  if (!x.result.converged) {
    s.rejected.push_back("extremal: Newton did not converge (" + x.result.message + ")");
    return;
  }
  Verification candidate = x.verification;
  const ReplayVerdict mine = judge_replay(problem, result_mode(problem), candidate);
  if (std::string why; !replay_at_least_as_good(mine, current_verdict(problem, s),
                                                replay_tolerances(problem, result_mode(problem)), &why)) {
    s.rejected.push_back("extremal (eps " + fmt::format("{:g}", x.settings.epsilon) + "): " + why);
    s.message += "; the PMP extremal is not adopted: " + why;
    return;
  }
  s.extremal_adopted = true;
  s.evaluation = reached_evaluation(problem, x.result.final_time, x.result.obstacle_penalty, x.result.collision_penalty);
  s.verification = x.verification;
  s.verification.hamiltonian_drift = x.result.hamiltonian_drift;
  s.trajectory = trajectory_of(x.result, problem.group.state_size(), problem.group.control_size());
  s.trajectory_columns = evaluator.trajectory_columns();
  s.trajectory_columns.push_back("H_eps");  // trajectory_of appends H_ε to every row
  settle_status(problem, true,
                "PMP extremal of the smoothed penalty Hamiltonian by indirect multiple shooting from the NLP's "
                "multipliers: " + x.message,
                "targets reached, independent simulation agrees", s);
}

bool wants_extremal(const Problem& p, Method method) {
  if (p.refine.transcription.mode != ConstraintMode::kSoft) return false;  // the penalty Hamiltonian is the soft J's
  return p.refine.extremal == ExtremalUse::kAlways || (p.refine.extremal == ExtremalUse::kAuto && method == Method::kPmp);
}

// Every trajectory and position of `s` (solved in the shifted coordinates) in the user's coordinates.
void unshift_solution(const Group& shifted, const LayoutShift& shift, Solution& s) {
  if (!shift.any()) return;
  const auto verification = [&](Verification& v) {
    unshift_rows(shifted, shift, v.trajectory);
    for (ConstraintExcursion* e : {&v.constraints.obstacle, &v.constraints.robots})
      if (e->found) {
        e->x += shift.x;
        e->y += shift.y;
      }
  };
  unshift_rows(shifted, shift, s.trajectory);
  verification(s.verification);
  for (StartResult& r : s.refinement.starts) {
    unshift_rows(shifted, shift, r.trajectory);
    verification(r.verification);
  }
  verification(s.extremal.verification);
  const Eigen::VectorXd offset = [&] {
    Eigen::VectorXd o = Eigen::VectorXd::Zero(shifted.state_size());
    for (int j = 0; j < shifted.robot_count(); ++j) {
      o[shifted.state_offset(j) + shifted.robot(j).model->position_x_index()] = shift.x;
      o[shifted.state_offset(j) + shifted.robot(j).model->position_y_index()] = shift.y;
    }
    return o;
  }();
  for (ExtremalSample& e : s.extremal.result.trajectory)
    if (e.x.size() == offset.size()) e.x += offset;
  for (Eigen::VectorXd& x : s.extremal.result.node_states)
    if (x.size() == offset.size()) x += offset;
}

Solution solve_here(const Problem& problem, Method method, const SomaProgress& progress, const StopRequest& stop,
                    IslandSearch* islands, const RefineProgress& refine_progress);

// The refinement's starts: the search's best route classes, then the geometric starts, timed by
// the layout and by the search's best (`s`, finished).
std::vector<StartGuess> refinement_starts(const Problem& problem, const ShootingEvaluator& evaluator,
                                          const std::vector<RouteArchive::Entry>& best_routes, const Solution& s,
                                          const StopRequest& stop) {
  std::vector<StartGuess> candidates = candidates_from_archive(evaluator, best_routes);
  if (!problem.refine.geometric_starts) return candidates;
  // Collision-aware routes round the obstacles first (the ranking keeps their order among equal
  // estimates); the straight lines below go through them and leave that to the NLP.
  RolloutSearchSettings rollout_search;
  rollout_search.threads = problem.optimizer.threads;
  rollout_search.stop = stop;
  std::vector<StartGuess> rollouts =
      rollout_candidates(problem, problem.refine.rollout_starts, problem.optimizer.seed, rollout_search);
  candidates.insert(candidates.begin(), std::make_move_iterator(rollouts.begin()), std::make_move_iterator(rollouts.end()));
  // Timed by the layout (1.25·T, with the priority starts) and by the search's best: which pace
  // suits a crowded layout differs. Where the robots meet depends on their pace, and so does the
  // optimum the NLP finds from there: on a four-robot swap through a gap d wide, keep-left/right at
  // 1.25·T converge to t_f = 1.84830 (two robots round the obstacles' outer sides), at 1.5·T to
  // 1.83375 (all four through the gap, in pairs); on irregular fields the brisk pace found optima
  // 0.5–7.8 % lower on 3 of 10 (docs/results.md). Small groups screen a start in 0.1–0.5 s, so
  // they also try a brisk and a slow pace.
  struct Pace {
    double t_f;
    const char* suffix;
    bool priorities;
  };
  const double travel = layout_travel_time(problem.group), paced = 1.25 * travel, searched = s.evaluation.t_f;
  std::vector<Pace> paces = {{paced, "", true}};
  if (std::abs(searched - paced) >= 0.05 * paced) paces.push_back({searched, "_searched_pace", false});
  if (problem.group.robot_count() < kPacedGroup) {
    paces.push_back({1.0 * travel, "_brisk_pace", false});
    paces.push_back({1.5 * travel, "_slow_pace", false});
  }
  for (const Pace& pace : paces)
    for (auto& c : straight_line_candidates(problem, pace.t_f, pace.priorities)) {
      c.route += pace.suffix;
      candidates.push_back(std::move(c));
    }
  return candidates;
}

// Another island's part of a refinement spread over the islands: island 0's starts (none when it
// does not refine), refined alike through `tasks` so that island 0's refinement finds every island
// at each of its steps. Island 0's report is the result; this island returns its own search only.
Solution refine_beside_island0(const Problem& problem, IslandSearch& islands, TaskRunner& tasks,
                               const StopRequest& stop, Solution s) {
  const std::string starts = islands.share({});
  if (!starts.empty()) refine_candidates(problem, start_guesses_from_bytes(starts), problem.refine, stop, {}, &tasks);
  return s;
}

}  // namespace

Solution solve(const Problem& problem, Method method, const SomaProgress& progress, const StopRequest& stop,
               IslandSearch* islands, const RefineProgress& refine_progress) {
  const LayoutShift shift = layout_shift(problem);
  if (!shift.any()) return solve_here(problem, method, progress, stop, islands, refine_progress);
  const Problem shifted = shifted_problem(problem, shift);
  Solution s = solve_here(shifted, method, progress, stop, islands, refine_progress);
  unshift_solution(shifted.group, shift, s);
  return s;
}

namespace {

Solution solve_here(const Problem& problem, Method method, const SomaProgress& progress, const StopRequest& stop,
                    IslandSearch* islands, const RefineProgress& refine_progress) {
  const auto start = std::chrono::steady_clock::now();
  const auto evaluator = make_evaluator(problem, method);
  SomaOptions options = problem.optimizer;
  options.generations = method == Method::kPmp ? problem.pmp.generations : problem.direct.generations;
  if (problem.refine.enabled && problem.refine.search_generations > 0)
    options.generations = std::min(options.generations, problem.refine.search_generations);
  const ModifiedSoma soma(options);
  const EvaluatorObjective objective(*evaluator);
  Solution s;
  s.method = method;
  s.searched = true;
  const bool refine = problem.refine.enabled;
  ArchiveObserver archive(*evaluator);
  SomaObserver observer;
  if (refine)
    observer = [&archive](int g, const std::vector<Eigen::VectorXd>& q, const std::vector<double>& f) { archive(g, q, f); };
  s.search = soma.evolve(objective, evaluator->search_space(), progress, {}, observer,
                         islands ? &islands->migration() : nullptr);
  // The refinement's starts: the best route classes of the archive, or of every island's archive.
  std::vector<RouteArchive::Entry> best_routes = archive.archive().best(problem.refine.starts);
  int routes_seen = archive.archive().size();
  // Spread, the refinement runs on every island alike; otherwise island 0 goes on alone.
  TaskRunner* spread = islands && refine ? islands->refinement_tasks() : nullptr;
  if (islands) {
    if (!islands->gather(s.search, best_routes, s.islands))
      return spread ? refine_beside_island0(problem, *islands, *spread, stop, std::move(s)) : s;
    RouteArchive merged;
    for (const RouteArchive::Entry& e : best_routes) merged.offer(e.route, e.value, e.q);
    best_routes = merged.best(problem.refine.starts);
    routes_seen = merged.size();
  }
  const auto stopped = [&] { return stop && stop(); };
  const auto cut = [&s](const char* stage) {
    if (s.interrupted) return;
    s.interrupted = true;
    s.interrupted_stage = stage;
  };
  if (s.search.stop == SomaStop::kInterrupted) cut("search");
  s.failed_evaluations = objective.failures();
  s.q = s.search.best;
  finish_solution(*evaluator, s);
  if (refine && !s.interrupted && stopped()) cut("refinement");  // asked to stop before it began
  const bool refining = refine && !s.interrupted;
  const std::vector<StartGuess> candidates =
      refining ? refinement_starts(problem, *evaluator, best_routes, s, stop) : std::vector<StartGuess>();
  // The other islands wait for these starts (refine_beside_island0), or for none.
  if (spread) islands->share(refining ? start_guesses_to_bytes(candidates) : std::string());
  if (refining) {
    s.refinement = refine_candidates(problem, candidates, problem.refine, stop, refine_progress, spread);
    s.refinement.routes_seen = routes_seen;
    if (stopped()) cut("refinement");
    // The default run keeps the constraints: a soft winner beyond the tolerance goes on to the hard problem.
    if (!s.interrupted) hard_from_soft(problem, s.refinement, stop, refine_progress);
    if (stopped()) cut("refinement");
    if (s.refinement.winner >= 0) adopt_refined(problem, s);
    if (s.refined && s.status == SolutionStatus::kLocallyOptimal && !s.refinement.hard_fallback &&
        wants_extremal(problem, method) && !s.interrupted) {
      s.extremal = certify_extremal(problem, s.refinement.starts[s.refinement.winner], extremal_settings(problem.refine), stop);
      if (stopped()) cut("extremal");
      else if (method == Method::kPmp) adopt_extremal(problem, *evaluator, s);
    }
  }
  if (s.interrupted)
    s.message += "; stopped during the " + s.interrupted_stage + ": the best result so far, not a finished solve";
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace

Solution evaluate_vector(const Problem& user, Method method, const Eigen::VectorXd& q) {
  const LayoutShift shift = layout_shift(user);
  const Problem shifted = shift.any() ? shifted_problem(user, shift) : Problem();
  const Problem& problem = shift.any() ? shifted : user;
  const auto start = std::chrono::steady_clock::now();
  const auto evaluator = make_evaluator(problem, method);
  if (std::string why; !evaluator->IsAdmissible({q.data(), static_cast<std::size_t>(q.size())}, &why))
    throw std::invalid_argument(why);
  Solution s;
  s.method = method;
  s.q = q;
  finish_solution(*evaluator, s);
  unshift_solution(problem.group, shift, s);
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

std::string Solution::BriefReport() const {
  std::ostringstream o;
  o << to_string(method) << ": " << to_string(status);
  if (status == SolutionStatus::kConstraintsViolated) o << " (" << message << ")";
  o << ", J = " << evaluation.J << ", t_f = " << evaluation.t_f
    << ", F = " << evaluation.F << ", sum delta = " << evaluation.sum_delta;
  if (verification.simulated) o << "; verified J = " << verification.J;
  if (searched) o << "; " << search.evaluations << " evaluations in " << search.wall_seconds << " s";
  return o.str();
}

std::string Solution::FullReport() const {
  std::ostringstream o;
  o << BriefReport() << "\n"
    << "  message: " << message << "\n"
    // The result's own numbers, labelled by the stage that produced them (the search's integration
    // statistics belong to the search's vector only).
    << (extremal_adopted ? "  extremal: " : refined ? "  nlp:      " : "  search:   ") << "t_f " << evaluation.t_f
    << ", sum_delta " << evaluation.sum_delta << ", P_phi " << evaluation.p_phi << ", P_chi " << evaluation.p_chi
    << ", F " << evaluation.F << ", J " << evaluation.J;
  if (refined || extremal_adopted) {
    // The winner's own grid: the mesh refinement may have split the requested one.
    const bool won = refinement.winner >= 0 && refinement.winner < static_cast<int>(refinement.starts.size());
    const int grid = won ? refinement.starts[refinement.winner].transcription.intervals : refinement.intervals;
    o << " (" << (extremal_adopted ? "indirect multiple shooting" : "multiple shooting, ")
      << (extremal_adopted ? "" : std::to_string(grid) + " intervals") << ")\n";
  } else {
    o << " (" << to_string(evaluation.status) << ", " << evaluation.stats.steps << " steps, " << evaluation.stats.events
      << " events)\n";
  }
  if (verification.simulated)
    o << "  verified: t_f " << verification.t_f << ", sum_delta " << verification.terminal_error << ", P_phi "
      << verification.p_phi << ", P_chi " << verification.p_chi << ", F " << verification.F << ", J "
      << verification.J << ", min obstacle clearance " << verification.min_obstacle_clearance
      << ", min robot distance " << verification.min_robot_distance << "\n";
  if (searched)
    o << "  optimizer: " << search.message << ", " << failed_evaluations << " failed integrations, "
      << search.threads << " threads\n";
  return o.str();
}

}  // namespace ocp_group
