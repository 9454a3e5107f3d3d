// Hard constraints in continuous time (hard_refinement.hpp): where a replay dips between the check
// points, which check points that calls for, and the hard optimum of the paper's problem.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/refinement/hard_refinement.hpp"
#include "ocp_group/refinement/nlp_solver.hpp"
#include "ocp_group/solve.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

const std::string kOneObstacle = test::one_robot_past_obstacle("[3.3, 0.29]", 0.3);

// The robot of kOneObstacle with nine more obstacles 8 m away: 10 constraints a point, a group
// that solves its hard problems on a working set, of which only the near obstacle can be part.
std::string near_and_far_obstacles() {
  std::string file = test::one_robot_past_obstacle("[3.3, 0.29]", 0.3);
  std::string far;
  for (int i = 0; i < 9; ++i) far += "  - {center: [" + std::to_string(0.7 * i) + ", 8.0], radius: 0.3}\n";
  const std::string key = "min_distance:";
  file.insert(file.find(key), far);
  return file;
}

// A start that bends `depth` m below the straight run past the near obstacle, with the controls of
// the straight run. Depth 2 keeps 2.29 from its centre, beyond the working set's reach of 3 radii;
// depth 0 runs through it.
Eigen::VectorXd run_start(const ShootingTranscription& tr, double depth) {
  Trajectory run;
  run.state_size = 3;
  run.control_size = 2;
  for (int i = 0; i <= 20; ++i)
    run.rows.push_back({1.2 * i / 20.0, 0.3 * i, -depth * std::sin(std::numbers::pi * i / 20.0), 0.0, 5.0, 5.0});
  return guess_from_trajectory(tr, run);
}

}  // namespace

TEST_CASE("the hard working set keeps the constraints within reach of contact", "[hard]") {
  const Problem p = load_problem_from_string(near_and_far_obstacles(), "near-and-far");
  REQUIRE(p.group.constraint_count() == 10);
  CHECK(uses_working_set(p));
  CHECK_FALSE(uses_working_set(paper_problem()));  // 5 constraints a point: every row
  TranscriptionSettings ts = p.refine.transcription;
  ts.mode = ConstraintMode::kHard;
  ts.intervals = 10;
  const ShootingTranscription tr(p, ts);
  // The robot standing at the nodes of a straight run, controls zero: every point of an interval
  // is at its node, x = 0.6·k, and the near obstacle (3.3, 0.29), r = 0.3, is within reach 2
  // (distance < 0.9) at x = 2.6 … 3.9: nodes 5 and 6, and the midpoints of intervals 5 and 6.
  Eigen::VectorXd z = Eigen::VectorXd::Zero(tr.variable_count());
  for (int k = 0; k <= 10; ++k) z[tr.state_index(k)] = 0.6 * k;
  z[tr.time_index()] = 1.0;
  const std::vector<std::vector<int>> set = hard_working_set(p, ts, z, 2.0, {});
  REQUIRE(set.size() == 19);
  const ConstraintRows& rows = tr.rows();
  for (int q = 0; q < 19; ++q) {
    const bool node = q < 9;
    const int k = node ? q + 1 : q - 9;
    INFO((node ? "node " : "midpoint ") << k);
    CHECK(set[q] == (k == 5 || k == 6 ? std::vector<int>{0} : std::vector<int>{}));
    CHECK(q == (node ? rows.node_point(k) : rows.midpoint_point(k)));
  }
  // A kept list stays; reach 0.1 (distance < 0.33) keeps none of this layout's points.
  std::vector<std::vector<int>> kept(19);
  kept[0] = {4};
  const std::vector<std::vector<int>> grown = hard_working_set(p, ts, z, 0.1, kept);
  CHECK(grown[0] == std::vector<int>{4});
  for (int q = 1; q < 19; ++q) CHECK(grown[q].empty());
}

// Started 2 m from the near obstacle, the first solve has none of its rows and runs straight
// through it; the check at its solution adds them and the hard optimum of every row is reached.
TEST_CASE("a working set grows to the constraints the solve comes near and ends at the full problem's optimum",
          "[hard]") {
  const Problem p = load_problem_from_string(near_and_far_obstacles(), "near-and-far");
  TranscriptionSettings ts = p.refine.transcription;
  ts.mode = ConstraintMode::kHard;
  ts.intervals = 20;
  const ShootingTranscription full(p, ts);
  const Eigen::VectorXd z0 = run_start(full, 2.0);
  REQUIRE(hard_working_set(p, ts, z0, 2.0, {}) == std::vector<std::vector<int>>(39));  // nothing near
  const NlpSolution every = solve_transcription(full, z0, p.refine.nlp_options());
  TranscriptionSettings set = ts;
  const NlpSolution working = solve_on_working_set(p, set, z0, p.refine.nlp_options(), nullptr, {}, StartKind::kCold);
  INFO(every.message << " / " << working.message);
  REQUIRE(every.converged());
  REQUIRE(working.converged());
  CHECK(working.t_f == Approx(every.t_f).epsilon(1e-5));
  // Its set: the near obstacle at some points, never a far one.
  REQUIRE(set.point_constraints.size() == 39);
  int kept = 0;
  for (const std::vector<int>& list : set.point_constraints) {
    for (int c : list) CHECK(c == 0);
    kept += static_cast<int>(list.size());
  }
  CHECK(kept > 0);
  CHECK(kept < 39);
  // The solution keeps the obstacle at every node and midpoint of the full transcription.
  Eigen::VectorXd g;
  REQUIRE(full.evaluate(working.z, nullptr, nullptr, &g, nullptr));
  CHECK(g.tail(full.inequality_count()).minCoeff() >= -1e-6);
}

TEST_CASE("a working set grows only after a converged solve", "[hard]") {
  // A straight run through the near obstacle on a set that left every row out: a converged solve
  // there would come near the obstacle and grow the set, but one stopped at its iteration limit
  // has spent its budget (the working set's solves share one limit) and says nothing.
  const Problem p = load_problem_from_string(near_and_far_obstacles(), "near-and-far");
  TranscriptionSettings ts = p.refine.transcription;
  ts.mode = ConstraintMode::kHard;
  ts.intervals = 20;
  ts.point_constraints.assign(39, {});
  const ShootingTranscription tr(p, ts);
  const Eigen::VectorXd z0 = run_start(tr, 0.0);
  const std::vector<std::vector<int>> near_start = hard_working_set(p, ts, z0, 2.0, {});
  REQUIRE(std::count(near_start.begin(), near_start.end(), std::vector<int>{0}) > 0);  // the start runs through it
  NlpOptions cut = p.refine.nlp_options();
  cut.max_iterations = 3;
  TranscriptionSettings set = ts;
  const NlpSolution stopped = solve_on_working_set(p, set, z0, cut, nullptr, {}, StartKind::kCold);
  CHECK(stopped.status == NlpStatus::kIterationLimit);
  CHECK(stopped.iterations == 3);
  CHECK(set.point_constraints == ts.point_constraints);
  // Converged, the same start grows the set to the near obstacle.
  TranscriptionSettings grown = ts;
  const NlpSolution solved = solve_on_working_set(p, grown, z0, p.refine.nlp_options(), nullptr, {}, StartKind::kCold);
  INFO(solved.message);
  CHECK(grown.point_constraints != ts.point_constraints);
}

TEST_CASE("interval_dips finds a constraint's minimum inside its interval", "[hard]") {
  const Problem p = load_problem_from_string(kOneObstacle, "one-obstacle");
  // A straight pass at 6 m/s, 0.29 from the centre of a radius 0.3 at t = 0.55: 0.01 inside.
  Trajectory replay;
  replay.state_size = 3;
  replay.control_size = 2;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 1e-3;
    replay.rows.push_back({t, 6.0 * t, 0.0, 0.0, 6.0, 6.0});
  }
  const std::vector<IntervalDip> dips = interval_dips(p, replay, 10, 1.0, 0.0, 1e-6);
  REQUIRE(dips.size() == 1);
  CHECK(dips[0].interval == 5);
  CHECK(dips[0].constraint == 0);
  CHECK(dips[0].t == Approx(0.55).margin(1e-6));
  CHECK(dips[0].fraction == Approx(0.5).margin(1e-5));
  CHECK(dips[0].violation == Approx(0.01).margin(1e-7));
  // A margin raises the bound, a threshold above the dip hides it.
  CHECK(interval_dips(p, replay, 10, 1.0, 0.005, 1e-6)[0].violation == Approx(0.015).margin(1e-7));
  CHECK(interval_dips(p, replay, 10, 1.0, 0.0, 0.02).empty());
  // On a non-uniform grid (a refined mesh) the dip lies in the interval whose span holds it.
  const std::vector<IntervalDip> uneven = interval_dips(p, replay, 3, 1.0, 0.0, 1e-6, {0.5, 0.1, 0.4});
  REQUIRE(uneven.size() == 1);
  CHECK(uneven[0].interval == 1);
  CHECK(uneven[0].fraction == Approx(0.5).margin(1e-5));
  CHECK(uneven[0].violation == Approx(0.01).margin(1e-7));
}

TEST_CASE("densified checks a dipping constraint at finer uniform fractions near its interval", "[hard]") {
  const std::vector<CheckPoint> first = densified({}, {{3, 1, 0.0, 0.4, 1e-3}}, 8, 6);
  // Intervals 2, 3, 4, fractions i/16 but the midpoint (checked already): 3 × 14.
  REQUIRE(first.size() == 42);
  CHECK(std::is_sorted(first.begin(), first.end()));
  for (std::size_t i = 0; i < first.size(); ++i) {
    CHECK(first[i].interval == 2 + static_cast<int>(i) / 14);
    CHECK(first[i].constraint == 1);
    const int j = static_cast<int>(i) % 14;
    const int at = j + 1 + (j >= 7);
    CHECK(first[i].fraction == Approx(at / 16.0).margin(1e-15));
  }
  // Twice as fine (i/32): the earlier points among them, nothing twice.
  const std::vector<CheckPoint> second = densified(first, {{3, 1, 0.0, 0.4, 4e-6}}, 16, 6);
  CHECK(second.size() == 3 * 30);
  CHECK(std::is_sorted(second.begin(), second.end()));
  // The first interval has no left neighbour; another constraint keeps its own points.
  const std::vector<CheckPoint> both = densified(second, {{0, 0, 0.0, 0.4, 3e-5}}, 2, 6);
  CHECK(both.size() == 3 * 30 + 2 * 2);
  CHECK(both.front().interval == 0);
  TranscriptionSettings ts;
  ts.mode = ConstraintMode::kHard;
  ts.intervals = 6;
  ts.check_points = both;
  std::string why;
  CHECK(ts.IsValid(&why));
  const Problem paper = paper_problem();
  const ShootingTranscription tr(paper, ts);
  CHECK(tr.constraint_count() == tr.rows().extras + 94);
  CHECK(tr.rows().per_point == 2 * static_cast<int>(paper.group.obstacles().size()) + 1);
  ts.check_points.push_back({5, 1.0, 0});  // fraction 1 is the next node
  CHECK_FALSE(ts.IsValid(&why));
}

TEST_CASE("a check point's state is the interval's integration stopped at its fraction", "[hard]") {
  Problem p = paper_problem();
  p.refine.transcription.mode = ConstraintMode::kHard;
  p.refine.transcription.intervals = 8;
  const ShootingTranscription tr(p, p.refine.transcription);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(tr.variable_count());
  const int n = p.group.state_size(), m = p.group.control_size();
  for (int k = 0; k <= 8; ++k) z.segment(tr.state_index(k), n) = p.group.initial_state();
  for (int k = 0; k < 8; ++k) z.segment(tr.control_index(k), m).setConstant(3.0 + k);
  z[tr.time_index()] = 2.0;
  Eigen::VectorXd g, x;
  REQUIRE(tr.evaluate(z, nullptr, nullptr, &g, nullptr));
  // At θ → 1 the check point is the end of the interval: the defect row gives it (X_{k+1} − Φ).
  tr.state_at(z, 2, 1.0 - 1e-12, x);
  const Eigen::VectorXd end = z.segment(tr.state_index(3), n) - g.segment(2 * n, n);
  CHECK((x - end).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("the paper's problem: hard constraints kept in continuous time at the reference optimum", "[hard][paper]") {
  Problem p = paper_problem();
  p.optimizer.threads = 2;
  p.refine.transcription.mode = ConstraintMode::kHard;
  if (test::sanitized()) p.refine.search_generations = 16;
  const Solution s = solve(p, Method::kDirect);
  INFO(s.FullReport());
  REQUIRE(s.status == SolutionStatus::kLocallyOptimal);
  // The reference: IPOPT with the constraints at the nodes and 3 points an interval on N = 400,
  // 1.7790. The uniform N = 80 grid with check points where the replay dips gave 1.78179 (seed 1;
  // with a blanket margin instead 1.78937); its mesh refined at the contacts and switches (the
  // intervals there in quarters) and checked where the replay dips, 1.77929, as N = 320 uniform
  // (1.77929) does (1.77942 with a margin on the refined mesh instead).
  CHECK(s.verification.t_f <= 1.7808);
  CHECK(s.verification.t_f >= 1.7770);
  CHECK(s.verification.min_obstacle_clearance >= -kHardClearanceTolerance);
  CHECK(s.verification.min_robot_distance >= p.group.min_distance() - kHardClearanceTolerance);
  const StartResult& w = s.refinement.starts[s.refinement.winner];
  CHECK(w.mesh_rounds >= 1);
  CHECK(w.transcription.intervals > p.refine.transcription.intervals);
  CHECK(w.transcription.margin == 0.0);  // check points where the refined mesh dips, no margin
  CHECK(w.check_points > 0);
}

TEST_CASE("without mesh refinement the paper's hard problem keeps its uniform grid and check points", "[hard][paper]") {
  Problem p = paper_problem();
  p.optimizer.threads = 2;
  p.refine.transcription.mode = ConstraintMode::kHard;
  p.refine.mesh_rounds = 0;
  if (test::sanitized()) p.refine.search_generations = 16;
  const Solution s = solve(p, Method::kDirect);
  INFO(s.FullReport());
  REQUIRE(s.status == SolutionStatus::kLocallyOptimal);
  CHECK(s.verification.t_f <= 1.7825);  // 1.78179 (seed 1)
  CHECK(s.verification.min_obstacle_clearance >= -kHardClearanceTolerance);
  CHECK(s.verification.min_robot_distance >= p.group.min_distance() - kHardClearanceTolerance);
  const StartResult& w = s.refinement.starts[s.refinement.winner];
  CHECK(w.mesh_rounds == 0);
  CHECK(w.transcription.intervals == p.refine.transcription.intervals);
  CHECK(w.transcription.interval_fractions.empty());
  CHECK(w.transcription.margin == 0.0);
  CHECK(w.check_points > 0);
}

TEST_CASE("the hard fallback goes on from the winner that breaks the tolerance, or from a clearly better finalist that does",
          "[hard]") {
  const auto finalist = [](double J, bool cuts) {
    StartResult s;
    s.finalist = s.reached = true;
    s.verification.simulated = true;
    s.verification.J = J;
    s.nlp.z = Eigen::VectorXd::Zero(3);
    s.verification.constraints.tolerance = 0.05;
    s.verification.constraints.obstacle.found = true;
    s.verification.constraints.obstacle.relative = cuts ? 0.09 : -0.1;
    s.verification.constraints.obstacle.value = cuts ? -0.056 : 0.06;
    s.feasible = !cuts;
    return s;
  };
  RefinementReport report;
  CHECK(fallback_start(report) == -1);  // no winner
  report.starts = {finalist(6.694, false), finalist(5.576, true), finalist(5.621, true), finalist(6.65, true)};
  report.winner = 0;
  CHECK(fallback_start(report) == 1);  // the best of those more than 1 % below the feasible winner
  report.starts[1].finalist = false;   // a start that was not converged does not count
  CHECK(fallback_start(report) == 2);
  report.starts[2].reached = false;    // nor one whose replay missed the targets
  CHECK(fallback_start(report) == -1);  // 6.65 is within 1 % of the winner
  report.starts[0] = finalist(6.694, true);
  CHECK(fallback_start(report) == 0);  // the winner itself breaks the tolerance
  report.starts[0].nlp.z.resize(0);
  CHECK(fallback_start(report) == -1);  // nothing to start from
}

TEST_CASE("eight robots in hard mode: every constraint kept, within 3 % of the soft optimum", "[hard][eight]") {
  if (test::sanitized()) {  // about 35 s in Release, minutes there; the paper's hard cases run the same stages
    WARN("skipped under the sanitizers");
    return;
  }
  Problem p = load_problem(test::source_path("data/eight_robot_circle.yaml"));
  p.optimizer.threads = 2;
  p.refine.transcription.mode = ConstraintMode::kHard;
  const Solution s = solve(p, Method::kDirect);
  INFO(s.FullReport());
  REQUIRE((s.status == SolutionStatus::kLocallyOptimal || s.status == SolutionStatus::kSolved));
  // The soft optimum of this file: t_f = 2.15170, J = 2.15284 (seed 1, defaults; 2.23688 before
  // the eased path guesses). Hard mode measured t_f = 2.15457 (+0.13 %; 2.25851 before): the robots
  // keep d and the radii exactly, where the penalties let them cut both by a little.
  CHECK(s.verification.t_f <= 1.03 * 2.15170);
  CHECK(s.verification.t_f >= 2.15170);
  CHECK(s.verification.min_obstacle_clearance >= -kHardClearanceTolerance);
  CHECK(s.verification.min_robot_distance >= p.group.min_distance() - kHardClearanceTolerance);
  const StartResult& w = s.refinement.starts[s.refinement.winner];
  CHECK(w.mesh_rounds == 0);  // default_mesh_rounds(8)
  CHECK(w.check_points > 0);
  // A second pair dips where the first met: a third check-point round holds it, with no margin
  // (a margin on every row for it cost two more solves and ended at t_f 2.15533).
  CHECK(w.transcription.margin == 0.0);
  CHECK(w.hard_rounds == 3);
}

// The reference value of an irregular field (data/irregular_field_06.yaml, docs/results.md): the
// default run, seed 1, finds t_f = 1.69435 by the hard fallback from keep_right's soft optimum
// (t_f 1.68841, 0.073 inside an obstacle). Before the path guesses kept their heading branch
// through a bend (path_trajectory.hpp) every build found 1.90769, 12.6 % slower, from a soft
// optimum 0.145 inside.
TEST_CASE("an irregular field's default run keeps every constraint at its reference t_f", "[hard][irregular]") {
  if (test::sanitized()) {  // about 10 s in Release
    WARN("skipped under the sanitizers");
    return;
  }
  Problem p = load_problem(test::source_path("data/irregular_field_06.yaml"));
  p.optimizer.threads = 2;
  const Solution s = solve(p, Method::kDirect);
  INFO(s.FullReport());
  REQUIRE(s.status == SolutionStatus::kLocallyOptimal);
  CHECK(s.refinement.hard_fallback);
  CHECK(s.verification.min_obstacle_clearance >= -kHardClearanceTolerance);
  CHECK(s.verification.min_robot_distance >= p.group.min_distance() - kHardClearanceTolerance);
  // IPOPT's tolerance moves t_f by ~1e-6; another basin would move it by 1e-3 or more (the soft
  // optimum lies 0.35 % below, through the obstacle).
  CHECK(s.verification.t_f == Approx(1.69435).epsilon(2e-4));
}

// A four-robot swap through a gap exactly d wide (data/four_robot_gap_swap.yaml). Its best known
// hard optimum, t_f = 1.83379 (docs/results.md: the uniform N = 400 grid with check points where
// the replay dips), sends the robots through the gap in two head-on pairs. Two things kept the
// defaults from it: keep-left/right at the layout's pace converge to 1.84830 (two robots round the
// obstacles' outer sides; seeds 2-4 ended there, +0.79 %), and a margin on every row of the refined
// mesh pushes the pairs apart in the gap (seed 1: 1.84079, +0.38 %). With the extra paces
// (solve.cpp) and check points on the refined mesh seeds 1-4 end at 1.83375 (-0.002 %: the refined
// mesh is finer than N = 400 at the contacts).
TEST_CASE("a four-robot swap through a narrow gap: hard mode within 0.2 % of its best known optimum", "[hard][gap]") {
  if (test::sanitized()) {  // about 10 s a seed in Release
    WARN("skipped under the sanitizers");
    return;
  }
  Problem p = load_problem(test::source_path("data/four_robot_gap_swap.yaml"));
  p.optimizer.threads = 2;
  p.refine.transcription.mode = ConstraintMode::kHard;
  for (const std::uint64_t seed : {1u, 2u}) {
    p.optimizer.seed = seed;
    const Solution s = solve(p, Method::kDirect);
    INFO("seed " << seed << "\n" << s.FullReport());
    REQUIRE(s.status == SolutionStatus::kLocallyOptimal);
    CHECK(s.verification.t_f <= 1.002 * 1.83379);
    CHECK(s.verification.t_f >= 0.999 * 1.83379);
    CHECK(s.verification.min_obstacle_clearance >= -kHardClearanceTolerance);
    CHECK(s.verification.min_robot_distance >= p.group.min_distance() - kHardClearanceTolerance);
  }
}
