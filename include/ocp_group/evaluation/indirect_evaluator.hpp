#pragma once
// The indirect (PMP) method: q = [ψ(0) (n, unit norm), q_T, one special value per control (m)].
// States and costates are integrated together; t_lim = t⁺ + q_T (SPEC §2–3).
#include "ocp_group/evaluation/penalty_hamiltonian.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"

namespace ocp_group {

class IndirectEvaluator final : public ShootingEvaluator {
 public:
  explicit IndirectEvaluator(const Problem& problem);

  Method method() const override { return Method::kPmp; }
  const SearchSpace& search_space() const override { return space_; }
  std::vector<std::string> parameter_names() const override;
  std::unique_ptr<EvaluatorScratch> make_scratch(const IntegratorSettings* settings = nullptr) const override;
  Evaluation evaluate(std::span<const double> q, EvaluatorScratch& scratch,
                      Trajectory* trajectory = nullptr) const override;
  std::vector<std::string> trajectory_columns() const override;

  const PenaltyHamiltonian& hamiltonian() const { return hamiltonian_; }

 private:
  PenaltyHamiltonian hamiltonian_;
  SearchSpace space_;
};

}  // namespace ocp_group
