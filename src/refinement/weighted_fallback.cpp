#include "ocp_group/refinement/weighted_fallback.hpp"

#include <stdexcept>
#include <string>

namespace ocp_group {

StartResult weighted_soft_solve(const Problem& problem, const StartResult& from, double factor, WorkerPool* pool,
                                const StopRequest& stop) {
  if (!(factor >= 1.0)) throw std::invalid_argument("weighted_soft_solve: a weight factor below 1");
  if (from.transcription.mode != ConstraintMode::kSoft)
    throw std::invalid_argument("weighted_soft_solve: the start is not a soft solution");
  Problem heavier = problem;
  heavier.cost.a *= factor;
  heavier.cost.b *= factor;
  ShootingTranscription tr(heavier, from.transcription);
  tr.use_pool(pool);
  couple_near(tr, from.nlp.z);
  NlpSolution nlp = solve_transcription(tr, from.nlp.z, problem.refine.nlp_options(), stop, StartKind::kResume, &from.nlp.duals);
  if (nlp.z.size() != tr.variable_count()) nlp.z = from.nlp.z;
  // The heavier problem's penalties and J are not the problem's: weighed again with its a and b.
  ShootingTranscription(problem, from.transcription).penalty_integrals(nlp.z, &nlp.p_phi, &nlp.p_chi);
  nlp.J = weighted_cost(problem.cost, nlp.t_f, 0.0, nlp.p_phi, nlp.p_chi).J;
  nlp.route = from.nlp.route.ends_with("_weighted") ? from.nlp.route : from.nlp.route + "_weighted";
  nlp.search_value = from.nlp.search_value;
  StartResult out = verified_start(problem, from.transcription, std::move(nlp));
  out.finalist = true;
  out.screen.status = NlpStatus::kNotRun;
  out.screen.route = out.nlp.route;
  return out;
}

}  // namespace ocp_group
