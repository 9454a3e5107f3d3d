#pragma once
// What both methods share: a search vector q goes in, an Evaluation (and optionally a trajectory)
// comes out. An evaluator is immutable and shared by threads; each thread brings its own Scratch.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ocp_group/evaluation.hpp"
#include "ocp_group/integrator_settings.hpp"
#include "ocp_group/problem.hpp"
#include "ocp_group/search_space.hpp"

namespace ocp_group {

class EvaluatorScratch {
 public:
  virtual ~EvaluatorScratch() = default;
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
  // Columns of a trajectory row after t (see Trajectory).
  virtual std::vector<std::string> trajectory_columns() const = 0;

  int dimension() const { return search_space().dimension(); }
  // A vector given from outside (--evaluate): the right length, finite, inside the search box. The
  // message names the first bad component by its parameter name.
  bool IsAdmissible(std::span<const double> q, std::string* why) const;
  const Problem& problem() const { return *problem_; }

 protected:
  // Throws std::invalid_argument naming the first bad value if !problem.IsValid().
  explicit ShootingEvaluator(const Problem& problem);
  // Fills t_f, Σδ, P_φ, P_χ, F, J and objective from the end of an integration.
  Evaluation finish(EvaluationStatus status, double t_f, const double* x, double obstacle_integral,
                    double collision_integral, const IntegrationStats& stats, std::string message) const;

 private:
  const Problem* problem_;
};

std::unique_ptr<ShootingEvaluator> make_evaluator(const Problem& problem, Method method);

}  // namespace ocp_group
