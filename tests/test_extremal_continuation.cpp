// Continuation of smoothed extremals, and the paper's problem (SPEC §6) reached by homotopy alone.
#include <catch2/catch.hpp>

#include <cmath>

#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/extremal/extremal_continuation.hpp"
#include "ocp_group/models/model_registry.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

TEST_CASE("continuation rejects bad settings and reports a start without an extremal", "[shooting]") {
  ContinuationSettings c;
  std::string why;
  REQUIRE(c.IsValid(&why));
  c.min_step = 2 * c.initial_step;
  REQUIRE_FALSE(c.IsValid(&why));
  c = {};
  c.growth = 0.5;
  REQUIRE_FALSE(c.IsValid(&why));
  // Costates of 1e3 saturate tanh at ε = 1e-3: ∂u/∂ψ = 0, the Jacobian is singular, the start fails.
  const Group g({{"p", ModelRegistry::instance().find("double_integrator"), Eigen::Vector4d(-1, 0, 0, 0),
                  Eigen::Vector4d::Zero(), Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)}},
                {}, 0.0);
  const auto family = [&](double) {
    ShootingProblem p{g, 0.0, 0.0, {}};
    p.settings.intervals = 4;
    p.settings.substeps = 10;
    return p;
  };
  const ExtremalGuess saturated{{0.0}, {Eigen::Vector4d(-1, 0, 0, 0)}, {Eigen::Vector4d(1e3, 1e3, 1e3, 1e3)}, 2.0};
  const ContinuationResult r = continue_extremal(family, saturated);
  REQUIRE_FALSE(r.converged);
  REQUIRE(r.solves == 1);
  REQUIRE(r.message.find("start") != std::string::npos);
}

namespace {

// The paper's problem (SPEC §6) reached by homotopy, without a direct solution: the penalty-free
// extremal (ε from 1 down to 1e-2), then the collision penalty with the endpoints pulled apart across
// the diagonal by ±1.2 and brought together (this chooses robot 1 to pass above), then the obstacles
// grown from nothing to their radius, then ε down to 1e-3.
ContinuationResult paper_problem_by_homotopy() {
  const Problem paper = paper_problem();
  const Group& g = paper.group;
  IndirectShootingSettings s;  // a coarse grid on the way, the study's M = 40 at the end
  s.intervals = 20;
  s.substeps = 50;
  const auto shifted = [&](double offset, double radius_scale) {
    std::vector<Robot> robots = g.robots();
    const Eigen::Vector2d across = offset * Eigen::Vector2d(-1, 1) / std::sqrt(2.0);
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector2d shift = j == 0 ? across : Eigen::Vector2d(-across);
      robots[j].initial.head<2>() += shift;
      robots[j].target.head<2>() += shift;
    }
    std::vector<CircularObstacle> obstacles = g.obstacles();
    for (CircularObstacle& o : obstacles) o.radius *= radius_scale;
    return Group(robots, obstacles, g.min_distance());
  };
  ExtremalGuess guess;  // the diagonals at full speed, θ bulging towards them
  guess.final_time = 1.6;
  for (int i = 0; i <= 40; ++i) {
    const double t = guess.final_time * i / 40, u = t / guess.final_time, k = 0.05 / std::sqrt(2.0);
    Eigen::VectorXd x(6), psi(6);
    x << 10 * u, 10 * u, M_PI / 4 * std::sin(M_PI * u), 10 - 10 * u, 10 - 10 * u, M_PI / 4 * std::sin(M_PI * u);
    psi << k, k, 0, -k, -k, 0;
    guess.times.push_back(t);
    guess.states.push_back(x);
    guess.costates.push_back(psi);
  }
  const Group free_group(g.robots(), {}, 0.0);
  ContinuationResult stage = continue_extremal(
      [&](double l) {
        ShootingProblem p{free_group, 0.0, 0.0, s};
        p.settings.epsilon = std::pow(10.0, -2.0 * l);
        return p;
      },
      guess, {0.25, 1e-2, 1.5});
  if (!stage.converged) return stage;
  int solves = stage.solves, iterations = stage.newton_iterations;
  const auto follow = [&](const std::function<ShootingProblem(double)>& family, const ExtremalGuess& from,
                          ContinuationSettings steps) {
    stage = continue_extremal(family, from, steps);
    solves += stage.solves;
    iterations += stage.newton_iterations;
    return stage.converged;
  };
  ExtremalGuess apart = guess_from(stage.extremal);
  const Eigen::Vector2d across = 1.2 * Eigen::Vector2d(-1, 1) / std::sqrt(2.0);
  for (Eigen::VectorXd& x : apart.states) {
    x.head<2>() += across;
    x.segment<2>(3) -= across;
  }
  const double a = paper.cost.a, b = paper.cost.b;
  if (follow([&](double l) { return ShootingProblem{shifted(1.2 * (1 - l), 0.0), a, b, s}; }, apart,
             {0.2, 1e-2, 1.5}) &&
      follow([&](double l) { return ShootingProblem{shifted(0.0, l), a, b, s}; }, guess_from(stage.extremal),
             {0.1, 1e-3, 1.5}) &&
      follow(
          [&](double l) {
            ShootingProblem p{g, a, b, s};
            p.settings.epsilon = std::pow(10.0, -2.0 - l);
            p.settings.intervals = 40;
            p.settings.substeps = 200;
            return p;
          },
          guess_from(stage.extremal), {0.5, 0.1, 2.0})) {
    stage.solves = solves;
    stage.newton_iterations = iterations;
  }
  return stage;
}

}  // namespace

TEST_CASE("the paper's problem reaches its smoothed extremal by homotopy", "[shooting][paper]") {
  if (test::sanitized()) {  // about 3 minutes there; the other shooting tests run the same code
    WARN("skipped under the sanitizers");
    return;
  }
  const ContinuationResult r = paper_problem_by_homotopy();
  INFO(r.message);
  REQUIRE(r.converged);
  const IndirectShootingResult& e = r.extremal;
  REQUIRE(e.residual_norm <= 1e-10);
  // The feasibility study (Python prototype, adaptive integration) found J = 1.74503 at ε = 1e-3, M = 40.
  REQUIRE(e.objective == Approx(1.74503).margin(1e-5));
  REQUIRE(e.hamiltonian_drift <= 1e-6);
  REQUIRE(e.obstacle_penalty > 1e-3);   // robot 1 slides along the upper obstacle …
  REQUIRE(e.collision_penalty > 1e-3);  // … while the robots touch
  REQUIRE((e.node_states.back() - paper_problem().group.target_state()).norm() < 1e-10);
  REQUIRE(e.iterations <= 10);  // the last step, from ε = 10^-2.5

  // A direct solution's accuracy, emulated: 51 samples of this extremal with errors of 1e-3 in the
  // states and t_f and 5e-5 (0.1 %) in the costates. The study needed 6 iterations from its NLP.
  ExtremalGuess coarse;
  coarse.final_time = e.final_time * (1 + 1e-3);
  for (int i = 0; i <= 50; ++i) {
    const ExtremalSample& sample = e.trajectory[(e.trajectory.size() - 1) * i / 50];
    Eigen::VectorXd x = sample.x, psi = sample.psi;
    for (int c = 0; c < 6; ++c) {
      x[c] += 1e-3 * std::sin(17.0 * i + c);
      psi[c] += 5e-5 * std::cos(13.0 * i + c);
    }
    coarse.times.push_back(sample.t);
    coarse.states.push_back(x);
    coarse.costates.push_back(psi);
  }
  IndirectShootingSettings s;
  s.epsilon = 1e-3;
  s.substeps = 200;
  const IndirectShootingResult again = solve_indirect_shooting(paper_problem().group, 2.0, 2.0, coarse, s);
  REQUIRE(again.converged);
  REQUIRE(again.iterations <= 8);
  REQUIRE(again.objective == Approx(e.objective).margin(1e-9));
}
