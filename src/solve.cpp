#include "ocp_group/solve.hpp"

#include "ocp_group/refinement/hard_refinement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ocp_group/search/evaluator_objective.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "ocp_group/problem/time_scale.hpp"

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
  const double eps = evaluator.problem().cost.epsilon;
  if (!s.verification.consistent()) {
    s.status = SolutionStatus::kUnverified;
    s.message = s.verification.message;
    for (const auto& d : s.verification.discrepancies) s.message += "; " + d;
  } else if (s.evaluation.sum_delta >= eps) {
    s.status = SolutionStatus::kTargetMissed;
    s.message = "the targets are not reached: sum of terminal errors " + std::to_string(s.evaluation.sum_delta);
    if (s.verification.constraints.violated())
      s.message += "; also " + s.verification.constraints.describe(evaluator.problem().group);
  } else if (s.verification.constraints.violated()) {
    s.status = SolutionStatus::kConstraintsViolated;
    s.message = s.verification.constraints.describe(evaluator.problem().group);
  } else {
    s.status = SolutionStatus::kSolved;
    s.message = "targets reached; independent simulation agrees; phase constraints kept within tolerance";
  }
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

// The refinement's winner becomes the result; the search's best stays in s.q and s.search.
void adopt_refined(const Problem& problem, Solution& s) {
  const StartResult& w = s.refinement.starts[s.refinement.winner];
  s.refined = true;
  s.evaluation = reached_evaluation(problem, w.nlp.t_f, w.nlp.p_phi, w.nlp.p_chi);
  s.verification = w.verification;
  s.trajectory = w.verification.trajectory;
  s.trajectory_columns = state_control_columns(problem.group);
  const bool hard = w.transcription.mode == ConstraintMode::kHard;
  std::ostringstream msg;
  msg << "refined by the NLP (" << to_string(w.transcription.mode) << " constraints, " << s.refinement.intervals
      << " intervals, route " << w.nlp.route << "): " << w.nlp.message;
  if (s.refinement.hard_fallback) {
    const StartResult& soft = s.refinement.starts[s.refinement.soft_winner];
    msg << "; the soft optimum (J = " << soft.verification.J << ") broke the tolerance ("
        << soft.verification.constraints.describe(problem.group) << "), so the hard problem was solved from it";
  }
  if (!w.verification.consistent()) {
    s.status = SolutionStatus::kUnverified;
    msg << "; the independent simulation differs";
    for (const auto& d : w.verification.discrepancies) msg << "; " << d;
  } else if (w.verification.constraints.violated()) {
    s.status = SolutionStatus::kConstraintsViolated;
    msg << "; " << w.verification.constraints.describe(problem.group);
    if (!hard)
      msg << "; the soft objective trades this clearance for time at the problem's weights a, b (no start kept "
             "every constraint): raise them, or ask for --constraints hard";
  } else if (hard && w.reached && !w.feasible) {
    // Within the problem's tolerance, but not within the hard mode's 1e-5: name the worst.
    s.status = SolutionStatus::kConstraintsViolated;
    const ConstraintCheck& c = w.verification.constraints;
    const double cut = c.obstacle.found ? -c.obstacle.value : 0.0;
    const double close = c.robots.found ? problem.group.min_distance() - c.robots.value : 0.0;
    msg << "; hard constraints not kept to " << kHardClearanceTolerance << ": ";
    if (cut >= close && c.obstacle.found)
      msg << "robot " << problem.group.robot(c.obstacle.robot).name << " is " << cut << " inside obstacle "
          << c.obstacle.other << " at t = " << c.obstacle.t << " s";
    else if (c.robots.found)
      msg << "robots " << problem.group.robot(c.robots.robot).name << " and " << problem.group.robot(c.robots.other).name
          << " pass " << close << " closer than d at t = " << c.robots.t << " s";
  } else if (w.nlp.converged) {
    s.status = SolutionStatus::kLocallyOptimal;
    msg << "; locally optimal, targets reached" << (hard ? ", clearances kept" : "") << ", independent simulation agrees";
  } else {
    s.status = SolutionStatus::kSolved;
    msg << "; not converged to the tolerance, but targets reached and verified";
  }
  s.message = msg.str();
}

// The converged extremal becomes the result of --method pmp: a PMP extremal of the smoothed penalty
// Hamiltonian with its costates and switching functions.
void adopt_extremal(const Problem& problem, const ShootingEvaluator& evaluator, Solution& s) {
  const ExtremalReport& x = s.extremal;
  s.extremal_adopted = true;
  s.evaluation = reached_evaluation(problem, x.result.final_time, x.result.obstacle_penalty, x.result.collision_penalty);
  s.verification = x.verification;
  s.verification.hamiltonian_drift = x.result.hamiltonian_drift;
  s.trajectory = trajectory_of(x.result, problem.group.state_size(), problem.group.control_size());
  s.trajectory_columns = evaluator.trajectory_columns();
  s.trajectory_columns.push_back("H_eps");  // trajectory_of appends H_ε to every row
  s.status = SolutionStatus::kLocallyOptimal;
  s.message = "PMP extremal of the smoothed penalty Hamiltonian by indirect multiple shooting from the NLP's "
              "multipliers: " + x.message + "; targets reached, independent simulation agrees";
}

bool wants_extremal(const Problem& p, Method method) {
  if (p.refine.transcription.mode != ConstraintMode::kSoft) return false;  // the penalty Hamiltonian is the soft J's
  return p.refine.extremal == ExtremalUse::kAlways || (p.refine.extremal == ExtremalUse::kAuto && method == Method::kPmp);
}

}  // namespace

Solution solve(const Problem& problem, Method method, const SomaProgress& progress, const StopRequest& stop,
               IslandSearch* islands) {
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
  if (islands) {
    if (!islands->gather(s.search, best_routes, s.islands)) return s;  // island 0 goes on alone
    RouteArchive merged;
    for (const RouteArchive::Entry& e : best_routes) merged.offer(e.route, e.value, e.q);
    best_routes = merged.best(problem.refine.starts);
    routes_seen = merged.size();
  }
  s.interrupted = s.search.stop == SomaStop::kInterrupted;
  s.failed_evaluations = objective.failures();
  s.q = s.search.best;
  finish_solution(*evaluator, s);
  if (refine && !s.interrupted && !(stop && stop())) {
    std::vector<StartGuess> candidates =
        candidates_from_archive(*evaluator, best_routes);
    if (problem.refine.geometric_starts) {
      // Timed by the layout and by the search's best: which pace suits a crowded layout differs.
      const double paced = 1.25 * layout_travel_time(problem.group), searched = s.evaluation.t_f;
      const bool distinct = std::abs(searched - paced) >= 0.05 * paced;
      for (int pace = 0; pace < (distinct ? 2 : 1); ++pace)
        for (auto& c : straight_line_candidates(problem, pace == 0 ? paced : searched, pace == 0)) {
          if (pace == 1) c.route += "_searched_pace";
          candidates.push_back(std::move(c));
        }
    }
    s.refinement = refine_candidates(problem, candidates, problem.refine, stop);
    s.refinement.routes_seen = routes_seen;
    // The default run keeps the constraints: a soft winner beyond the tolerance goes on to the hard problem.
    hard_from_soft(problem, s.refinement, stop);
    if (s.refinement.winner >= 0) adopt_refined(problem, s);
    if (s.refined && s.status == SolutionStatus::kLocallyOptimal && !s.refinement.hard_fallback &&
        wants_extremal(problem, method) && !(stop && stop())) {
      IndirectShootingSettings is;
      is.epsilon = problem.refine.extremal_epsilon;
      is.intervals = problem.refine.extremal_intervals;
      is.substeps = problem.refine.extremal_substeps;
      s.extremal = certify_extremal(problem, s.refinement.starts[s.refinement.winner], is);
      if (method == Method::kPmp && s.extremal.converged() && !s.extremal.verification.constraints.violated())
        adopt_extremal(problem, *evaluator, s);
    }
  }
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

Solution evaluate_vector(const Problem& problem, Method method, const Eigen::VectorXd& q) {
  const auto start = std::chrono::steady_clock::now();
  const auto evaluator = make_evaluator(problem, method);
  if (std::string why; !evaluator->IsAdmissible({q.data(), static_cast<std::size_t>(q.size())}, &why))
    throw std::invalid_argument(why);
  Solution s;
  s.method = method;
  s.q = q;
  finish_solution(*evaluator, s);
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
    << "  search:   t_f " << evaluation.t_f << ", sum_delta " << evaluation.sum_delta << ", P_phi "
    << evaluation.p_phi << ", P_chi " << evaluation.p_chi << ", F " << evaluation.F << ", J " << evaluation.J
    << " (" << to_string(evaluation.status) << ", " << evaluation.stats.steps << " steps, "
    << evaluation.stats.events << " events)\n";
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
