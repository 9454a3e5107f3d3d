#pragma once
// What both methods share: a search vector q goes in, an Evaluation (and optionally a trajectory)
// comes out. An evaluator is immutable and shared by threads; each thread brings its own Scratch.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ocp_group/evaluation/batch_kernel.hpp"
#include "ocp_group/evaluation/search_layout.hpp"
#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/problem/integrator_settings.hpp"
#include "ocp_group/problem/problem.hpp"
#include "ocp_group/optimizer/search_space.hpp"

namespace ocp_group {

class EvaluatorScratch {
 public:
  virtual ~EvaluatorScratch() = default;
  // The batch kernel serves only a scratch that integrates with the problem's own settings.
  bool problem_integrator = true;
  std::unique_ptr<BatchWorkspace> batch;  // created on the first evaluate_batch
};

class ShootingEvaluator {
 public:
  virtual ~ShootingEvaluator() = default;
  virtual Method method() const = 0;
  virtual const SearchSpace& search_space() const = 0;
  virtual std::vector<std::string> parameter_names() const = 0;
  // Scratch for one thread, integrating with `settings` (the problem's integrator if null).
  virtual std::unique_ptr<EvaluatorScratch> make_scratch(const IntegratorSettings* settings = nullptr) const = 0;
  // Never throws for a numerical failure: the status says what happened and objective is kFailureValue.
  virtual Evaluation evaluate(std::span<const double> q, EvaluatorScratch& scratch,
                              Trajectory* trajectory = nullptr) const = 0;
  // Evaluates out.size() vectors stored one after the other in qs: by the batch kernel where the
  // problem has one (batch_kernel.hpp), else one by one with evaluate().
  void evaluate_batch(std::span<const double> qs, std::span<Evaluation> out, EvaluatorScratch& scratch) const;
  // Evaluates what the feed supplies, as it supplies it (batch_kernel.hpp): the batch kernel's lanes
  // take the next vector as soon as their last one finishes.
  void evaluate_feed(EvaluationFeed& feed, EvaluatorScratch& scratch) const;
  // The lane kernel of the search (null: the scalar path only).
  const BatchKernel* batch_kernel() const { return batch_kernel_.get(); }
  // Columns of a trajectory row after t (see Trajectory).
  virtual std::vector<std::string> trajectory_columns() const = 0;

  int dimension() const { return search_space().dimension(); }
  // Where each component of q sits (search_layout.hpp).
  SearchLayout layout() const { return SearchLayout::of(*problem_, method()); }
  // A vector given from outside (--evaluate): the right length, finite, inside the search box. The
  // message names the first bad component by its parameter name.
  bool IsAdmissible(std::span<const double> q, std::string* why) const;
  const Problem& problem() const { return *problem_; }

  // Fills t_f, Σδ, P_φ, P_χ, F, J and objective from the end of an integration (of either path).
  Evaluation finish(EvaluationStatus status, double t_f, const double* x, double obstacle_integral,
                    double collision_integral, const IntegrationStats& stats, std::string message) const;

 protected:
  // Throws std::invalid_argument naming the first bad value if !problem.IsValid().
  explicit ShootingEvaluator(const Problem& problem);
  // Called by a derived constructor once its search space is set.
  void enable_batch_kernel() { batch_kernel_ = BatchKernel::make(*this, problem_->integrator); }

 private:
  const Problem* problem_;
  std::unique_ptr<BatchKernel> batch_kernel_;
};

std::unique_ptr<ShootingEvaluator> make_evaluator(const Problem& problem, Method method);

}  // namespace ocp_group
