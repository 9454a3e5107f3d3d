#include "ocp_group/evaluation/shooting_evaluator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ocp_group/evaluation/direct_evaluator.hpp"
#include "ocp_group/evaluation/indirect_evaluator.hpp"

namespace ocp_group {

ShootingEvaluator::ShootingEvaluator(const Problem& problem) : problem_(&problem) {
  std::string why;
  if (!problem.IsValid(&why)) throw std::invalid_argument("invalid problem: " + why);
}

bool ShootingEvaluator::IsAdmissible(std::span<const double> q, std::string* why) const {
  const SearchSpace& space = search_space();
  std::ostringstream err;
  if (static_cast<int>(q.size()) != dimension()) {
    err << "the " << to_string(method()) << " search vector of this problem has " << dimension() << " components, got "
        << q.size();
  } else {
    const std::vector<std::string> names = parameter_names();
    for (int i = 0; i < dimension() && err.tellp() == 0; ++i) {
      const std::string name = i < static_cast<int>(names.size()) ? names[i] : std::to_string(i);
      if (!std::isfinite(q[i]))
        err << "component " << i + 1 << " (" << name << ") is " << q[i] << "; every component must be finite";
      else if (q[i] < space.lower[i] || q[i] > space.upper[i])
        err << "component " << i + 1 << " (" << name << ") is " << q[i] << ", outside the " << to_string(method())
            << " search box [" << space.lower[i] << ", " << space.upper[i] << "]";
    }
  }
  if (why) *why = err.str();
  return err.tellp() == 0;
}

Evaluation ShootingEvaluator::finish(EvaluationStatus status, double t_f, const double* x,
                                     double obstacle_integral, double collision_integral,
                                     const IntegrationStats& stats, std::string message) const {
  const CostSettings& cost = problem_->cost;
  Evaluation e;
  e.status = status;
  e.stats = stats;
  e.message = std::move(message);
  e.t_f = t_f;
  e.sum_delta = problem_->group.terminal_error_sum(x);
  const CostValue v = cost_value(cost, e.t_f, e.sum_delta, obstacle_integral, collision_integral);
  e.p_phi = v.p_phi;
  e.p_chi = v.p_chi;
  e.F = v.F;
  e.J = v.J;
  const double value = cost.objective == ObjectiveKind::kTime ? e.J : e.F;
  e.objective = (is_failure(status) || !std::isfinite(value)) ? kFailureValue : value;
  return e;
}

void ShootingEvaluator::evaluate_batch(std::span<const double> qs, std::span<Evaluation> out,
                                       EvaluatorScratch& scratch) const {
  const std::size_t d = dimension();
  if (batch_kernel_ && scratch.problem_integrator) {
    if (!scratch.batch) scratch.batch = batch_kernel_->make_workspace();
    batch_kernel_->evaluate(qs, out, *scratch.batch);
    return;
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(qs.subspan(i * d, d), scratch);
}

void ShootingEvaluator::evaluate_feed(EvaluationFeed& feed, EvaluatorScratch& scratch) const {
  if (batch_kernel_ && scratch.problem_integrator) {
    if (!scratch.batch) scratch.batch = batch_kernel_->make_workspace();
    batch_kernel_->evaluate(feed, *scratch.batch);
    return;
  }
  std::span<const double> q;
  int tag;
  while (feed.next(q, tag)) feed.done(tag, evaluate(q, scratch));
}

std::unique_ptr<ShootingEvaluator> make_evaluator(const Problem& problem, Method method) {
  if (method == Method::kPmp) return std::make_unique<IndirectEvaluator>(problem);
  return std::make_unique<DirectEvaluator>(problem);
}

}  // namespace ocp_group
