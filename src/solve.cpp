#include "ocp_group/solve.hpp"

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "ocp_group/evaluator_objective.hpp"
#include "ocp_group/shooting_evaluator.hpp"

namespace ocp_group {

const char* to_string(SolutionStatus status) {
  switch (status) {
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

}  // namespace

Solution solve(const Problem& problem, Method method, const SomaProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const auto evaluator = make_evaluator(problem, method);
  SomaOptions options = problem.optimizer;
  options.generations = method == Method::kPmp ? problem.pmp.generations : problem.direct.generations;
  const ModifiedSoma soma(options);
  const EvaluatorObjective objective(*evaluator);
  Solution s;
  s.method = method;
  s.searched = true;
  s.search = soma.evolve(objective, evaluator->search_space(), progress);
  s.interrupted = s.search.stop == SomaStop::kInterrupted;
  s.failed_evaluations = objective.failures();
  s.q = s.search.best;
  finish_solution(*evaluator, s);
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
