// The third stage: the NLP's solution and multipliers become a PMP extremal by indirect multiple
// shooting, through the same code the command runs.
#include <catch2/catch.hpp>

#include <cmath>

#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/extremal/extremal_stage.hpp"
#include "ocp_group/solve.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

TEST_CASE("double integrator: NLP multipliers are the costates, and the extremal has T = 2", "[extremal]") {
  // (−1, 0) to rest at the origin, |a| ≤ 1 per axis, from (−1, −1): both axes have T* = 2 with one
  // switch at t = 1, so neither is singular.
  Problem p = double_integrator_problem(-1.0, 0.0);
  Robot r = p.group.robot(0);
  r.initial = Eigen::Vector4d(-1.0, -1.0, 0.0, 0.0);
  r.control_lower = Eigen::Vector2d(-1.0, -1.0);
  r.control_upper = Eigen::Vector2d(1.0, 1.0);
  p.group = Group({r}, {}, 0.0);
  p.refine.transcription.intervals = 40;  // the switch at t = 1 falls on node 20
  const ShootingTranscription tr(p, p.refine.transcription);
  Trajectory line;
  line.state_size = 4;
  line.control_size = 2;
  for (int i = 0; i <= 10; ++i) line.rows.push_back({0.3 * i, -1.0 + 0.1 * i, -1.0 + 0.1 * i, 0.0, 0.0, 0.0, 0.0});
  StartResult start;
  start.transcription = tr.settings();
  start.nlp = solve_transcription(tr, guess_from_trajectory(tr, line), p.refine.nlp_options());
  REQUIRE(start.nlp.converged());
  CHECK(start.nlp.t_f == Approx(2.0).margin(1e-6));

  // ψ(t_{k+1}) = +λ_k: the maximum principle's costate, ψ_v ∝ (1 − t) on each axis, ψ_x > 0.
  const ExtremalGuess guess = extremal_guess(tr, start.nlp);
  REQUIRE(guess.costates.size() == 41u);
  CHECK(guess.costates[10][0] > 0.0);
  CHECK(guess.costates[10][2] > 0.0);   // before the switch: accelerate, u = +1 = sign(ψ_v)
  CHECK(guess.costates[30][2] < 0.0);   // after it: brake
  CHECK(guess.costates[10][2] == Approx(-guess.costates[30][2]).epsilon(0.05));  // linear through 0 at t = 1

  IndirectShootingSettings is;
  // One default per knob: a library caller of certify_extremal gets what the command runs.
  const RefineSettings refine;
  CHECK(is.substeps == refine.extremal_substeps);
  CHECK(is.intervals == refine.extremal_intervals);
  CHECK(is.epsilon == refine.extremal_epsilon);
  is.epsilon = 1e-3;
  is.intervals = 20;
  is.substeps = 200;  // as the command runs it (refine.extremal_substeps)
  const ExtremalReport x = certify_extremal(p, start, is);
  INFO(x.message);
  REQUIRE(x.result.converged);
  CHECK(x.result.residual_norm <= 1e-8);
  // The smoothed control is admissible and slower than bang-bang by O(ε²) (the indirect tests).
  CHECK(x.result.final_time >= 2.0 - 1e-9);
  CHECK(x.result.final_time <= 2.0 + 1e-5);
  CHECK(x.result.hamiltonian_drift <= 1e-6);
  CHECK(x.verification.consistent());
  CHECK(x.sign_agreement == 1.0);
}

TEST_CASE("the paper's problem by --method pmp ends on a verified PMP extremal", "[extremal][pmp]") {
  Problem p = paper_problem();
  p.optimizer.threads = 2;
  if (test::sanitized()) p.refine.search_generations = 8;
  const Solution s = solve(p, Method::kPmp);
  INFO(s.FullReport() << "\n" << s.extremal.message);
  REQUIRE(s.extremal.ran);
  REQUIRE(s.extremal_adopted);
  REQUIRE(s.status == SolutionStatus::kLocallyOptimal);
  const IndirectShootingResult& r = s.extremal.result;
  CHECK(r.iterations <= 15);
  CHECK(r.residual_norm <= 1e-8);
  CHECK(r.hamiltonian_drift <= 1e-6);
  // The feasibility study's smoothed optimum at ε = 1e-3, M = 40: J = 1.74503.
  CHECK(r.objective == Approx(1.74503).margin(2e-4));
  CHECK(s.verification.J == Approx(r.objective).margin(1e-3));
  CHECK(s.verification.terminal_error < p.cost.epsilon);
  CHECK(s.extremal.sign_agreement >= 0.95);
  CHECK(s.trajectory.has_costates);
  CHECK(s.trajectory_columns.back() == "H_eps");
}
