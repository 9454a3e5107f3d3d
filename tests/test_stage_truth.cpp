// Hostile input, round 2: every stage's status comes from its verified replay alone (one tolerance
// table), a stage's result replaces another's only if its replay is at least as good, every stage
// stops when asked and says which one was cut, work is bounded at load time, and the answer does not
// depend on where the origin is.
#include <catch2/catch.hpp>

#include <cmath>
#include <regex>

#include "ocp_group/extremal/extremal_stage.hpp"
#include "ocp_group/output/output.hpp"
#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/problem/layout_shift.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/solve.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

// A replay of the paper's layout with its worst excursions set by hand.
Verification replay(double obstacle_cut, double robots_gap, double terminal_error, double J) {
  const Problem p = paper_problem();
  Verification v;
  v.simulated = true;
  v.terminal_error = terminal_error;
  v.J = J;
  v.t_f = J;
  v.constraints.tolerance = p.constraint_tolerance;
  v.constraints.obstacle = {true, obstacle_cut / 2.0, -obstacle_cut, 0.8, 0, 1, 5.0, 4.0};
  const double d = p.group.min_distance();
  v.constraints.robots = {true, (d - robots_gap) / d, robots_gap, 0.9, 0, 1, 5.0, 5.0};
  return v;
}

Problem translated(Problem p, double dx, double dy) {
  std::vector<Robot> robots = p.group.robots();
  for (Robot& r : robots) {
    r.initial[0] += dx;
    r.initial[1] += dy;
    r.target[0] += dx;
    r.target[1] += dy;
  }
  std::vector<CircularObstacle> obstacles = p.group.obstacles();
  for (CircularObstacle& o : obstacles) {
    o.x += dx;
    o.y += dy;
  }
  p.group = Group(std::move(robots), std::move(obstacles), p.group.min_distance());
  return p;
}

}  // namespace

TEST_CASE("one tolerance table: hard mode allows no cut the soft mode tolerates", "[truth]") {
  const Problem p = paper_problem();
  // The fault: margin_rounds 0 left a replay 0.018 inside an obstacle and robots closer than d,
  // reported locally_optimal "clearances kept".
  Verification soft = replay(0.018, 1.99, 1e-6, 1.8), hard = soft;
  const ReplayVerdict s = judge_replay(p, ConstraintMode::kSoft, soft);
  const ReplayVerdict h = judge_replay(p, ConstraintMode::kHard, hard);
  CHECK(s.outcome == ReplayOutcome::kSound);
  REQUIRE(h.outcome == ReplayOutcome::kConstraintsViolated);
  CHECK_FALSE(h.kept);
  CHECK(hard.constraints.tolerance == 0.0);  // what summary.yaml says is what was judged
  CHECK(hard.constraints.absolute == kHardClearanceTolerance);
  // A cut within the replay's accuracy is kept in hard mode too.
  Verification close = replay(0.5 * kHardClearanceTolerance, 2.0 - 0.5 * kHardClearanceTolerance, 1e-6, 1.8);
  CHECK(judge_replay(p, ConstraintMode::kHard, close).kept);
  CHECK_THAT(h.describe(), Catch::Contains("inside obstacle 1") && Catch::Contains("robots r1 and r2 pass 1.99 apart"));
}

TEST_CASE("every finding of a replay is named, whatever the status", "[truth]") {
  const Problem p = paper_problem();
  // The fault: a ring jumped between check points ended unverified with the 35 %-of-r cut named nowhere.
  Verification v = replay(0.7, 3.0, 1e-6, 1.8);
  v.discrepancies.push_back("J: search 1.5, verified 1.8 (tolerance 0.01)");
  const ReplayVerdict r = judge_replay(p, ConstraintMode::kHard, v);
  CHECK(r.outcome == ReplayOutcome::kConstraintsViolated);
  CHECK_THAT(r.describe(), Catch::Contains("0.70 inside obstacle 1") && Catch::Contains("differs"));
}

TEST_CASE("a stage replaces another only if its replay is at least as good", "[truth]") {
  const Problem p = paper_problem();
  const ReplayTolerances table = replay_tolerances(p, ConstraintMode::kSoft);
  Verification nlp_v = replay(0.04, 2.5, 1e-6, 1.74491);
  const ReplayVerdict nlp = judge_replay(p, ConstraintMode::kSoft, nlp_v);
  std::string why;
  SECTION("an extremal that misses the targets by 7 epsilon") {
    Verification x = replay(0.04, 2.5, 7 * p.cost.epsilon, 1.74);
    REQUIRE_FALSE(replay_at_least_as_good(judge_replay(p, ConstraintMode::kSoft, x), nlp, table, &why));
    CHECK_THAT(why, Catch::Contains("misses the targets"));
  }
  SECTION("an extremal 48 % worse (extremal_epsilon 0.1)") {
    Verification x = replay(0.04, 2.5, 1e-6, 1.48 * 1.74491);
    REQUIRE_FALSE(replay_at_least_as_good(judge_replay(p, ConstraintMode::kSoft, x), nlp, table, &why));
    CHECK_THAT(why, Catch::Contains("48% above"));
  }
  SECTION("the paper's extremal, 6e-5 above the NLP, is adopted") {
    Verification x = replay(0.04, 2.5, 1e-6, 1.74503);
    CHECK(replay_at_least_as_good(judge_replay(p, ConstraintMode::kSoft, x), nlp, table, &why));
  }
}

TEST_CASE("the paper's pmp solve adopts the extremal, and rejects it when it is worse", "[truth][slow]") {
  Problem p = paper_problem();
  p.optimizer.seed = 1;
  p.optimizer.threads = 2;
  const Solution s = solve(p, Method::kPmp);
  REQUIRE(s.extremal.ran);
  CHECK(s.extremal_adopted);
  CHECK(s.status == SolutionStatus::kLocallyOptimal);
  p.refine.extremal_epsilon = 0.1;  // allowed; its extremal is far from the NLP's optimum
  const Solution w = solve(p, Method::kPmp);
  REQUIRE(w.extremal.ran);
  CHECK_FALSE(w.extremal_adopted);
  REQUIRE_FALSE(w.rejected.empty());
  CHECK_THAT(w.rejected.front(), Catch::StartsWith("extremal"));
  CHECK(w.evaluation.J == Approx(1.7449).margin(2e-3));  // the NLP's answer stays
  CHECK_THAT(summary_yaml(p, w, {}), Catch::Contains("rejected:"));
}

TEST_CASE("hard mode without margin rounds says what the replay shows", "[truth][slow]") {
  Problem p = paper_problem();
  p.optimizer.seed = 1;
  p.optimizer.threads = 2;
  p.refine.transcription.mode = ConstraintMode::kHard;
  p.refine.margin_rounds = 0;
  Solution s = solve(p, Method::kDirect);
  INFO(s.message);
  Verification v = s.verification;
  const ReplayVerdict r = judge_replay(p, ConstraintMode::kHard, v);
  if (s.status == SolutionStatus::kLocallyOptimal || s.status == SolutionStatus::kSolved) {
    CHECK(r.kept);
  } else {
    CHECK(s.status == SolutionStatus::kConstraintsViolated);
    CHECK_THAT(s.message, Catch::Contains("inside obstacle") || Catch::Contains("apart"));
  }
}

TEST_CASE("a stop during the refinement or the extremal is marked with its stage", "[truth][signal]") {
  Problem p = paper_problem();
  p.optimizer.seed = 1;
  p.optimizer.threads = 2;
  SECTION("refinement") {
    // The search runs whole; the first poll after it is the refinement's.
    bool searching = true;
    const Solution s = solve(
        p, Method::kDirect,
        [&](const GenerationRecord& r, const Eigen::VectorXd&) {
          searching = r.generation < 48;
          return true;
        },
        [&] { return !searching; });
    CHECK(s.search.stop != SomaStop::kInterrupted);
    REQUIRE(s.interrupted);
    CHECK(s.interrupted_stage == "refinement");
    CHECK_THAT(s.message, Catch::Contains("stopped during the refinement"));
    CHECK(summary_yaml(p, s, {}).find("interrupted_stage: refinement") != std::string::npos);
  }
  SECTION("extremal: a stop ends Newton at once") {
    const Solution s = solve(p, Method::kDirect);
    REQUIRE(s.refinement.winner >= 0);
    IndirectShootingSettings is;
    is.substeps = 200;
    int polls = 0;
    const ExtremalReport x =
        certify_extremal(p, s.refinement.starts[s.refinement.winner], is, [&] { return ++polls > 1; });
    CHECK_FALSE(x.result.converged);
    CHECK(x.result.message == "stopped");
    CHECK(x.result.iterations <= 1);
  }
}

TEST_CASE("the verification evaluates the solution at its own t_f", "[truth]") {
  Problem p = paper_problem();
  p.optimizer.seed = 1;
  p.optimizer.threads = 2;
  const Solution s = solve(p, Method::kDirect);
  REQUIRE(s.refined);
  CHECK(s.verification.t_f == s.evaluation.t_f);
  CHECK(s.verification.J == Approx(s.evaluation.J).margin(1e-4));
  // An early-stop reading, where there is one, lies before t_f and is reported apart.
  if (std::isfinite(s.verification.early_stop_t)) CHECK(s.verification.early_stop_t < s.verification.t_f);
}

TEST_CASE("summary.yaml numbers are floats to a YAML 1.1 reader too", "[truth][output]") {
  Problem p = paper_problem();
  p.integrator.rtol = 1e-06;
  p.cost.epsilon = 1e-02;
  p.constraint_tolerance = 5e-20;
  Solution s;
  s.method = Method::kDirect;
  s.q = Eigen::VectorXd::Constant(3, 1e-7);
  s.wall_seconds = 2e+21;
  const std::string y = summary_yaml(p, s, {});
  // YAML 1.1 floats need a dot: no plain scalar of the form 1e-06 may remain.
  const std::regex no_dot(R"((^|[\s\[,])[-+]?[0-9]+[eE][-+]?[0-9]+($|[\s,\]}]))");
  CHECK_FALSE(std::regex_search(y, no_dot));
  CHECK_THAT(y, Catch::Contains("rtol: 1.0e-06") && Catch::Contains("1.0e-07"));
  const std::string series = series_yaml(Method::kDirect, std::vector<SeriesRow>{{"run-01", 1, "solved", 1e-8, 2.0, 1e-8, 1.0}});
  CHECK_FALSE(std::regex_search(series, no_dot));
}

TEST_CASE("the answer does not depend on where the origin is", "[truth][scale][slow]") {
  // Translation leaves every length and time of the problem unchanged, so the same search (one
  // seed) and refinement must find the same optimum: J within 1e-4 relative, the refinement's
  // convergence tolerance on this problem (the 10-seed spread of docs/results.md is 1e-4 too).
  Problem p = paper_problem();
  p.optimizer.seed = 1;
  p.optimizer.threads = 2;
  CHECK_FALSE(layout_shift(p).any());  // the paper's origin lies in its layout: solved as given
  const Solution base = solve(p, Method::kDirect);
  REQUIRE(base.status == SolutionStatus::kLocallyOptimal);
  // One solve per offset, no sections: Catch would solve the base again for each section.
  for (const double offset : {1e5 + 0.3, -1e6 + 0.7}) {
    INFO("translated by " << offset);
    const Problem q = translated(p, offset, 0.5 * offset);
    REQUIRE(layout_shift(q).any());
    const Solution s = solve(q, Method::kDirect);
    INFO(s.message);
    CHECK(s.status == SolutionStatus::kLocallyOptimal);
    CHECK(s.evaluation.J == Approx(base.evaluation.J).epsilon(1e-4));
    CHECK(s.verification.J == Approx(base.verification.J).epsilon(1e-4));
    // Reported in the user's coordinates: the last row is at the targets.
    REQUIRE_FALSE(s.trajectory.rows.empty());
    CHECK(s.trajectory.rows.back()[1] == Approx(10.0 + offset).margin(0.05));
    CHECK(s.trajectory.rows.back()[2] == Approx(10.0 + 0.5 * offset).margin(0.05));
  }
}

TEST_CASE("a scaled copy of a layout gives the same J", "[truth][scale][slow]") {
  // Two double integrators swap places between the paper's obstacles. Lengths × k with times kept:
  // control and node bounds × k, ε × k, the terminal weight c / k (δ ∝ k), the penalty weights
  // a, b / k⁴ (μ(r² − ‖·‖²)² ∝ k⁴): the same problem in other units, so the same J. Measured
  // agreement 5e-9 relative (the mirror-image routes it may pick have equal J); 1e-5 allows for
  // IPOPT's tolerance 1e-7 on a KKT error scaled differently in each unit. The soft objective is
  // asked for explicitly: its optimum cuts d by 8 %, and the default's hard fallback from it runs
  // some 340 IPOPT iterations, which under the sanitizers (10× slower) reach IPOPT's CPU limit in one
  // unit and not the other: a test of the time limit, not of the units.
  const auto make = [](double k) {
    const auto f = [](double v) { return std::to_string(v); };
    return load_problem_from_string(
        "robots:\n"
        "  - {name: r1, model: double_integrator, initial: [0, 0, 0, 0], target: [" + f(10 * k) + ", " + f(10 * k) +
        ", 0, 0], control_lower: [" + f(-10 * k) + ", " + f(-10 * k) + "], control_upper: [" + f(10 * k) + ", " +
        f(10 * k) + "]}\n"
        "  - {name: r2, model: double_integrator, initial: [" + f(10 * k) + ", " + f(10 * k) +
        ", 0, 0], target: [0, 0, 0, 0], control_lower: [" + f(-10 * k) + ", " + f(-10 * k) + "], control_upper: [" +
        f(10 * k) + ", " + f(10 * k) + "]}\n"
        "obstacles:\n  - {center: [" + f(5 * k) + ", " + f(8 * k) + "], radius: " + f(2 * k) + "}\n"
        "  - {center: [" + f(5 * k) + ", " + f(2 * k) + "], radius: " + f(2 * k) + "}\n"
        "min_distance: " + f(2 * k) + "\nepsilon: " + f(0.01 * k) + "\nepsilon0: 0.1\n"
        "weights: {a: " + std::to_string(2.0 / std::pow(k, 4)) + ", b: " + std::to_string(2.0 / std::pow(k, 4)) +
        ", c: " + f(1.0 / k) + "}\nobjective: time\n"
        "direct: {t_plus: 4, dt: 0.25, node_bounds: [" + f(-20 * k) + ", " + f(20 * k) + "], time_shift_bounds: [-2, 1]}\n"
        "optimizer: {population: 32, seed: 3, threads: 2}\nintegrator: {type: rk4, rk4_dt: 0.01}\n"
        "refine: {constraints: soft}\n");
  };
  const Solution base = solve(make(1.0), Method::kDirect);
  REQUIRE(base.refined);
  REQUIRE_FALSE(base.refinement.hard_fallback);
  // One solve per scale, no sections: Catch would solve the base again for each section.
  for (const double k : {10.0, 0.1}) {
    INFO("scaled by " << k);
    const Solution s = solve(make(k), Method::kDirect);
    REQUIRE(s.refined);
    CHECK(s.evaluation.J == Approx(base.evaluation.J).epsilon(1e-5));
    CHECK(s.verification.J == Approx(base.verification.J).epsilon(1e-5));
    CHECK(s.status == base.status);
  }
}
