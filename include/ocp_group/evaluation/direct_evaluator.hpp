#pragma once
// The direct method (SPEC §4): q = [K node values per control component (component-major), q_T]
// (search_layout.hpp).
// Each control is linear between nodes t_k = kΔt, clipped to its bounds, held after the last node.
#include "ocp_group/evaluation/controlled_state_system.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"

namespace ocp_group {

class DirectEvaluator final : public ShootingEvaluator {
 public:
  explicit DirectEvaluator(const Problem& problem);

  Method method() const override { return Method::kDirect; }
  const SearchSpace& search_space() const override { return space_; }
  std::vector<std::string> parameter_names() const override;
  std::unique_ptr<EvaluatorScratch> make_scratch(const IntegratorSettings* settings = nullptr) const override;
  Evaluation evaluate(std::span<const double> q, EvaluatorScratch& scratch,
                      Trajectory* trajectory = nullptr) const override;
  std::vector<std::string> trajectory_columns() const override;

  int node_count() const { return layout_.nodes; }
  // The group's control vector at time t for search vector q.
  void control_at(std::span<const double> q, double t, double* u) const;
  // Interior node times Δt, 2Δt, …, (K−1)Δt: where the control has a kink.
  std::span<const double> node_times() const { return node_times_; }

 private:
  SearchLayout layout_;
  SearchSpace space_;
  std::vector<double> node_times_;
};

// The direct method's control for one search vector, as a signal (kinks at the nodes).
class NodeControl final : public ControlSignal {
 public:
  explicit NodeControl(const DirectEvaluator& evaluator) : evaluator_(evaluator) {}
  void set_vector(std::span<const double> q) { q_ = q; }
  void at(double t, double* u) const override { evaluator_.control_at(q_, t, u); }
  std::span<const double> breakpoints() const override;

 private:
  const DirectEvaluator& evaluator_;
  std::span<const double> q_;
};

}  // namespace ocp_group
