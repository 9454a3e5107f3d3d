#pragma once
// A ShootingEvaluator seen as an optimizer Objective: one evaluator scratch (CVODE memory) per
// thread, and a count of the evaluations whose integration failed.
#include <atomic>

#include "ocp_group/modified_soma.hpp"
#include "ocp_group/shooting_evaluator.hpp"

namespace ocp_group {

class EvaluatorObjective final : public Objective {
 public:
  explicit EvaluatorObjective(const ShootingEvaluator& evaluator) : evaluator_(evaluator) {}

  std::unique_ptr<Scratch> make_scratch() const override {
    auto s = std::make_unique<Holder>();
    s->scratch = evaluator_.make_scratch();
    return s;
  }
  double value(std::span<const double> q, Scratch* scratch) const override {
    const Evaluation e = evaluator_.evaluate(q, *static_cast<Holder*>(scratch)->scratch);
    if (is_failure(e.status)) failures_.fetch_add(1, std::memory_order_relaxed);
    return e.objective;
  }
  long long failures() const { return failures_.load(); }

 private:
  struct Holder final : Scratch {
    std::unique_ptr<EvaluatorScratch> scratch;
  };
  const ShootingEvaluator& evaluator_;
  mutable std::atomic<long long> failures_{0};
};

}  // namespace ocp_group
