#pragma once
// A ShootingEvaluator seen as an optimizer Objective: one evaluator scratch (CVODE memory) per
// thread, and a count of the evaluations whose integration failed.
#include <atomic>
#include <vector>

#include "ocp_group/optimizer/modified_soma.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"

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
  // The batch kernel where the problem has one; a point's value does not depend on its batch.
  void values(std::span<const double> batch, std::span<double> out, Scratch* scratch) const override {
    auto& h = *static_cast<Holder*>(scratch);
    h.evaluations.resize(out.size());  // grows to the largest batch once
    evaluator_.evaluate_batch(batch, h.evaluations, *h.scratch);
    long long failed = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] = h.evaluations[i].objective;
      failed += is_failure(h.evaluations[i].status);
    }
    if (failed) failures_.fetch_add(failed, std::memory_order_relaxed);
  }
  void values(PointFeed& feed, Scratch* scratch) const override {
    struct Adapter final : EvaluationFeed {
      PointFeed& feed;
      long long failed = 0;
      explicit Adapter(PointFeed& f) : feed(f) {}
      bool next(std::span<const double>& q, int& tag) override { return feed.next(q, tag); }
      void done(int tag, const Evaluation& e) override {
        failed += is_failure(e.status);
        feed.done(tag, e.objective);
      }
    } adapter(feed);
    evaluator_.evaluate_feed(adapter, *static_cast<Holder*>(scratch)->scratch);
    if (adapter.failed) failures_.fetch_add(adapter.failed, std::memory_order_relaxed);
  }
  long long failures() const { return failures_.load(); }

 private:
  struct Holder final : Scratch {
    std::unique_ptr<EvaluatorScratch> scratch;
    std::vector<Evaluation> evaluations;
  };
  const ShootingEvaluator& evaluator_;
  mutable std::atomic<long long> failures_{0};
};

}  // namespace ocp_group
