// The fallback's soft solve with heavier weights (weighted_fallback.hpp): from a soft optimum that
// cuts an obstacle, the heavier problem's solution cuts it less and takes longer, and its J and
// feasibility are judged under the problem's own weights.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/refinement/weighted_fallback.hpp"
#include "ocp_group/solve.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

// One robot straight through an obstacle of radius 0.3 on its line: the soft optimum at the
// problem's weights (a = 2) drives through it, 0.2 or more inside (test_refinement.cpp).
Problem through_small_obstacle() {
  Problem p = load_problem_from_string(test::one_robot_past_obstacle("[3, 0.05]", 0.3), "small-obstacle");
  p.optimizer.threads = 2;
  p.refine.search_generations = 8;
  p.refine.hard_fallback = false;
  return p;
}

}  // namespace

TEST_CASE("heavier weights pull a soft optimum out of the obstacle it cuts, judged by the problem's weights",
          "[refine][fallback]") {
  const Problem p = through_small_obstacle();
  const Solution soft = solve(p, Method::kDirect);
  INFO(soft.FullReport());
  REQUIRE(soft.refined);
  const StartResult& from = soft.refinement.starts[soft.refinement.winner];
  REQUIRE(from.verification.min_obstacle_clearance < -0.2);

  // The fallback's factors in turn, each from the last: at 10 and 100 the straight line stays the
  // optimum (a short pass through the middle costs little penalty); at 1000 the robot goes round.
  std::vector<StartResult> chain;
  for (const double f : kFallbackWeightFactors) {
    chain.push_back(weighted_soft_solve(p, chain.empty() ? from : chain.back(), f, nullptr));
    const StartResult& w = chain.back();
    INFO("x" << f << ": t_f " << w.nlp.t_f << ", clearance " << w.verification.min_obstacle_clearance);
    REQUIRE(w.reached);
    CHECK(w.nlp.route == from.nlp.route + "_weighted");  // "_weighted" once, however many rounds
    CHECK(w.transcription.mode == ConstraintMode::kSoft);
    CHECK(w.transcription.intervals == from.transcription.intervals);
    // J is the problem's (a = 2), not the heavier problem's: t_f plus the penalty at a = 2, and the
    // replay agrees with it.
    CHECK(w.nlp.J == Approx(w.nlp.t_f + w.nlp.p_phi).epsilon(1e-12));
    CHECK(w.verification.J == Approx(w.nlp.J).epsilon(1e-3));
    // A heavier problem's optimum, judged by the problem's J, cannot beat the problem's own
    // optimum of the same basin (but by the solves' tolerance: IPOPT stops within ~1e-6 of J); and
    // its cut never deepens.
    CHECK(w.verification.J >= from.verification.J * (1.0 - 1e-5));
    CHECK(w.verification.min_obstacle_clearance >= from.verification.min_obstacle_clearance - 1e-6);
  }
  REQUIRE(std::size(kFallbackWeightFactors) >= 3);
  const StartResult& round = chain[2];  // a, b times 1000
  CHECK(kFallbackWeightFactors[2] == 1000.0);
  // Round the obstacle: within the tolerance (5 % of 0.3), t_f up by the detour (about 0.035 s).
  CHECK(round.verification.min_obstacle_clearance > -0.015);
  CHECK(round.feasible);
  CHECK_FALSE(round.verification.constraints.violated());
  CHECK(round.nlp.t_f > from.nlp.t_f + 0.02);
  CHECK(round.nlp.t_f < from.nlp.t_f + 0.1);
  // At the problem's weights the penalty is now small: the cut is 50 times shallower.
  CHECK(round.nlp.p_phi < from.nlp.p_phi);
  // The next factor goes on from it and cuts less still.
  CHECK(chain[3].verification.min_obstacle_clearance >= round.verification.min_obstacle_clearance - 1e-6);
}

TEST_CASE("the weighted solve refuses a factor below 1 and a hard start", "[refine][fallback]") {
  const Problem p = through_small_obstacle();
  StartResult start;
  start.transcription = p.refine.transcription;
  start.transcription.mode = ConstraintMode::kSoft;
  CHECK_THROWS_WITH(weighted_soft_solve(p, start, 0.5, nullptr), Catch::Contains("factor below 1"));
  CHECK_THROWS_WITH(weighted_soft_solve(p, start, std::numeric_limits<double>::quiet_NaN(), nullptr),
                    Catch::Contains("factor below 1"));
  start.transcription.mode = ConstraintMode::kHard;
  CHECK_THROWS_WITH(weighted_soft_solve(p, start, 10.0, nullptr), Catch::Contains("not a soft solution"));
}

// A robot inside a closed ring of overlapping obstacles: every way out cuts one (by 0.14 of r = 0.6
// at best, between two of them), so the hard problem has no solution and no weight keeps the
// constraints. The default run goes through the whole fallback and says so.
TEST_CASE("a layout no trajectory can keep goes through the whole fallback and says so", "[refine][fallback]") {
  std::string obstacles;
  for (int i = 0; i < 10; ++i) {
    const double a = 2.0 * 3.14159265358979 * i / 10.0;
    obstacles += "  - {center: [" + std::to_string(1.5 * std::cos(a)) + ", " + std::to_string(1.5 * std::sin(a)) +
                 "], radius: 0.6}\n";
  }
  std::string file = test::one_robot_past_obstacle("[40, 40]", 0.3);  // that obstacle far away
  file.insert(file.find("min_distance:"), obstacles);
  Problem p = load_problem_from_string(file, "ring");
  p.optimizer.threads = 2;
  p.refine.search_generations = 4;
  std::vector<std::string> lines;
  const Solution s = solve(p, Method::kDirect, {}, {}, nullptr, [&](const std::string& l) { lines.push_back(l); });
  INFO(s.FullReport());
  REQUIRE(s.refined);
  CHECK(s.status == SolutionStatus::kConstraintsViolated);
  CHECK(s.refinement.fallback_tried);
  CHECK_FALSE(s.refinement.hard_fallback);
  CHECK(s.refinement.fallback_weight_factor == 0.0);
  CHECK_THAT(s.message, Catch::Contains("did not keep every constraint either"));
  CHECK_THAT(s.message, Catch::Contains("10000"));
  // The hard solve, then a weighted solve per factor while they reach the targets.
  int hard = 0, weighted = 0;
  for (const StartResult& st : s.refinement.starts) {
    hard += st.nlp.route.ends_with("_hard");
    weighted += st.nlp.route.ends_with("_weighted");
  }
  CHECK(hard == 1);
  CHECK(weighted >= 1);
  CHECK(weighted <= static_cast<int>(std::size(kFallbackWeightFactors)));
  const auto said = [&](const std::string& what) {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
  };
  CHECK(said("soft solve with the weights a, b times 10:"));
  // The replay says where: the deepest cut is one of the ring's obstacles, well past the tolerance.
  CHECK(s.verification.min_obstacle_clearance < -0.05);
}
