// The dual half of a warm start (dual_start.hpp): IPOPT's multipliers carried to the next hard
// solve, on the same grid, on a split grid, and with more check points.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <span>

#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/refinement/dual_start.hpp"
#include "ocp_group/refinement/nlp_solver.hpp"
#include "cli_helpers.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

// One robot driving 6 m past an obstacle that a straight line cuts by 0.01: the hard optimum
// touches it on an arc, so constraint multipliers are non-zero there.
const std::string kPass = test::one_robot_past_obstacle("[3.0, 0.29]", 0.3);

TranscriptionSettings hard_grid(const Problem& p, int N) {
  TranscriptionSettings ts = p.refine.transcription;
  ts.intervals = N;
  ts.mode = ConstraintMode::kHard;
  ts.margin = 0.0;
  return ts;
}

NlpSolution cold_hard_solve(const Problem& p, const ShootingTranscription& tr) {
  Trajectory line;
  line.state_size = 3;
  line.control_size = 2;
  for (int i = 0; i <= 10; ++i) line.rows.push_back({1.2 * i / 10.0, 0.6 * i, 0.0, 0.0, 5.0, 5.0});
  return solve_transcription(tr, guess_from_trajectory(tr, line), p.refine.nlp_options());
}

}  // namespace

TEST_CASE("a hard solve started at its own solution and multipliers stops at once", "[hard][duals]") {
  const Problem p = load_problem_from_string(kPass, "pass");
  const ShootingTranscription tr(p, hard_grid(p, 20));
  const NlpSolution first = cold_hard_solve(p, tr);
  INFO(first.message);
  REQUIRE(first.converged());
  REQUIRE(first.duals.fits(tr));
  // The robot is pushed round the obstacle: some constraint multiplier is active.
  CHECK(first.duals.constraints.tail(tr.inequality_count()).cwiseAbs().maxCoeff() > 1e-3);
  // The same grid maps every multiplier to itself.
  const NlpDuals same = prolong_duals(tr, first.duals, tr);
  REQUIRE(same.fits(tr));
  CHECK(same.constraints == first.duals.constraints);
  CHECK(same.lower == first.duals.lower);
  CHECK(same.upper == first.duals.upper);
  // From the primal-dual solution IPOPT is at its optimum: a few iterations at most, against a
  // primal start alone that must find its multipliers again.
  const NlpSolution hot = solve_transcription(tr, first.z, p.refine.nlp_options(), {}, StartKind::kHot, &same);
  const NlpSolution primal = solve_transcription(tr, first.z, p.refine.nlp_options(), {}, StartKind::kHot);
  INFO(hot.message << " / " << primal.message);
  REQUIRE(hot.converged());
  CHECK(hot.iterations <= 5);  // measured: 4 (acceptable), against 9 from the point alone
  CHECK(hot.iterations < primal.iterations);
  CHECK(hot.t_f == Approx(first.t_f).epsilon(1e-6));  // IPOPT's acceptable stop (tolerance 1e-5)
}

TEST_CASE("multipliers carried to a split grid: costates at the old nodes, control bounds shared by length",
          "[hard][duals]") {
  const Problem p = load_problem_from_string(kPass, "pass");
  const int N = 10;
  const ShootingTranscription coarse(p, hard_grid(p, N));
  const NlpSolution sol = cold_hard_solve(p, coarse);
  INFO(sol.message);
  REQUIRE(sol.converged());
  // Interval 4 split into quarters, interval 5 into halves: 14 intervals.
  TranscriptionSettings ts = hard_grid(p, 14);
  for (int k = 0; k < N; ++k) {
    const int parts = k == 4 ? 4 : k == 5 ? 2 : 1;
    for (int i = 0; i < parts; ++i) ts.interval_fractions.push_back(0.1 / parts);
  }
  const ShootingTranscription fine(p, ts);
  const NlpDuals d = prolong_duals(coarse, sol.duals, fine);
  REQUIRE(d.fits(fine));
  const int n = 3, m = 2;
  const std::vector<int> first = {0, 1, 2, 3, 4, 8, 10, 11, 12, 13, 14};  // fine index of coarse node k
  const ConstraintRows& cr = coarse.rows();
  const ConstraintRows& fr = fine.rows();
  for (int k = 1; k <= N; ++k)  // the defect ending at coarse node k keeps its costate
    CHECK((d.constraints.segment(fr.defects + (first[k] - 1) * n, n) -
           sol.duals.constraints.segment(cr.defects + (k - 1) * n, n)).norm() <= 1e-15);
  // Inside interval 4: halfway between the costates of nodes 4 and 5.
  const Eigen::VectorXd mid = 0.5 * (sol.duals.constraints.segment(cr.defects + 3 * n, n) +
                                     sol.duals.constraints.segment(cr.defects + 4 * n, n));
  CHECK((d.constraints.segment(fr.defects + 5 * n, n) - mid).norm() <= 1e-12);
  CHECK(d.constraints.segment(fr.terminal, n) == sol.duals.constraints.segment(cr.terminal, n));
  for (int k = 0; k < N; ++k) {  // a control bound's multiplier summed over the parts
    Eigen::VectorXd lower = Eigen::VectorXd::Zero(m), upper = Eigen::VectorXd::Zero(m);
    for (int f = first[k]; f < first[k + 1]; ++f) {
      lower += d.lower.segment(fine.control_index(f), m);
      upper += d.upper.segment(fine.control_index(f), m);
    }
    CHECK((lower - sol.duals.lower.segment(coarse.control_index(k), m)).norm() <= 1e-12);
    CHECK((upper - sol.duals.upper.segment(coarse.control_index(k), m)).norm() <= 1e-12);
  }
  // A constraint point at a coarse point's time keeps that point's density (multiplier over the
  // time the point stands for: a quarter of the intervals beside a node, half of a midpoint's).
  const auto fine_node_weight = [&](int f) { return 0.25 * (fine.interval_share(f - 1) + fine.interval_share(f)); };
  double largest = 0.0;
  for (int k = 1; k < N; ++k) {
    const double mu = sol.duals.constraints[cr.node_row(k)];
    largest = std::max(largest, std::abs(mu));
    CHECK(d.constraints[fr.node_row(first[k])] == Approx(mu * fine_node_weight(first[k]) / 0.05).margin(1e-15));
  }
  for (int k = 0; k < N; ++k) {
    const double mu = sol.duals.constraints[cr.midpoint_row(k)];
    largest = std::max(largest, std::abs(mu));
    if (k == 4) {  // its midpoint is fine node 6 (0.45 = 0.4 + 2 · 0.025)
      CHECK(d.constraints[fr.node_row(6)] == Approx(mu * fine_node_weight(6) / 0.05).margin(1e-15));
    } else if (k == 5) {  // fine node 9 (0.55 = 0.5 + 0.05)
      CHECK(d.constraints[fr.node_row(9)] == Approx(mu * fine_node_weight(9) / 0.05).margin(1e-15));
    } else {
      CHECK(d.constraints[fr.midpoint_row(first[k])] == Approx(mu).margin(1e-15));
    }
  }
  CHECK(largest > 1e-3);  // the contact arc is among the points checked
  // A point between: interval 4's last quarter's midpoint (0.4875) takes node 5's density (0.0125
  // away, against 0.0375 to interval 4's midpoint), times its own weight 0.0125.
  CHECK(d.constraints[fr.midpoint_row(7)] == Approx(sol.duals.constraints[cr.node_row(5)] * 0.0125 / 0.05).margin(1e-15));
  // The split grid solves from the prolonged point and these multipliers to the same optimum.
  const NlpSolution next = solve_transcription(fine, prolong_split(coarse, sol.z, fine), p.refine.nlp_options(), {}, StartKind::kHot, &d);
  INFO(next.message);
  REQUIRE(next.converged());
  CHECK(next.t_f == Approx(sol.t_f).epsilon(2e-3));
  // A grid that does not keep the coarse nodes gets no multipliers.
  CHECK_FALSE(prolong_duals(coarse, sol.duals, ShootingTranscription(p, hard_grid(p, 15))).fits(ShootingTranscription(p, hard_grid(p, 15))));
}

TEST_CASE("multipliers carried to more check points: the old points keep theirs, the new start at zero",
          "[hard][duals]") {
  const Problem p = load_problem_from_string(kPass, "pass");
  TranscriptionSettings ts = hard_grid(p, 10);
  ts.check_points = {{5, 0.25, 0}};
  const ShootingTranscription before(p, ts);
  const NlpSolution sol = cold_hard_solve(p, before);
  REQUIRE(sol.converged());
  ts.check_points = {{4, 0.3, 0}, {5, 0.25, 0}, {5, 0.75, 0}};
  const ShootingTranscription after(p, ts);
  const NlpDuals d = prolong_duals(before, sol.duals, after);
  REQUIRE(d.fits(after));
  CHECK(d.constraints[after.rows().extra_row(0)] == 0.0);
  CHECK(d.constraints[after.rows().extra_row(1)] == sol.duals.constraints[before.rows().extra_row(0)]);
  CHECK(d.constraints[after.rows().extra_row(2)] == 0.0);
  // Everything before the check points is the same grid's: copied.
  const int extras = before.rows().extras;
  CHECK(d.constraints.head(extras) == sol.duals.constraints.head(extras));
  // Soft and hard rows differ: no multipliers across modes.
  TranscriptionSettings soft = hard_grid(p, 10);
  soft.mode = ConstraintMode::kSoft;
  const ShootingTranscription other(p, soft);
  CHECK_FALSE(prolong_duals(before, sol.duals, other).fits(other));
}

// A working set (TranscriptionSettings::point_constraints) changes which rows a point has: a
// multiplier goes to the row of the same constraint, and a row the old set did not have starts at 0.
TEST_CASE("multipliers carried between working sets follow their constraints", "[hard][duals]") {
  std::string file = kPass;
  file.insert(file.find("min_distance:"), "  - {center: [10, 10], radius: 0.5}\n");  // constraint 1
  const Problem p = load_problem_from_string(file, "pass");
  const TranscriptionSettings every = hard_grid(p, 4);
  TranscriptionSettings some = every;
  some.point_constraints = {{0, 1}, {1}, {}, {0}, {0, 1}, {1}, {0}};  // nodes 1–3, midpoints 0–3
  const ShootingTranscription all(p, every), part(p, some);
  REQUIRE(part.constraint_count() == all.constraint_count() - 6);  // 8 of 14 point rows
  NlpDuals d;
  d.constraints = Eigen::VectorXd::LinSpaced(all.constraint_count(), 1.0, static_cast<double>(all.constraint_count()));
  d.lower = Eigen::VectorXd::Zero(all.variable_count());
  d.upper = Eigen::VectorXd::Zero(all.variable_count());
  const NlpDuals down = prolong_duals(all, d, part);
  REQUIRE(down.fits(part));
  const ConstraintRows &ar = all.rows(), &pr = part.rows();
  for (int q = 0; q < 7; ++q) {
    const std::span<const int> at = pr.constraints_at(q);
    for (std::size_t i = 0; i < at.size(); ++i)
      CHECK(down.constraints[pr.first[q] + static_cast<int>(i)] == d.constraints[ar.first[q] + at[i]]);
  }
  const NlpDuals up = prolong_duals(part, down, all);
  REQUIRE(up.fits(all));
  for (int q = 0; q < 7; ++q)
    for (int c = 0; c < 2; ++c) {
      const std::span<const int> at = pr.constraints_at(q);
      const bool had = std::find(at.begin(), at.end(), c) != at.end();
      CHECK(up.constraints[ar.first[q] + c] == (had ? d.constraints[ar.first[q] + c] : 0.0));
    }
  CHECK(up.constraints.head(ar.nodes) == d.constraints.head(ar.nodes));  // defects and terminal rows
}

TEST_CASE("an ipopt.opt in the working directory changes no solve", "[refine][options]") {
  // IPOPT reads ./ipopt.opt by default; the solver's options must be NlpOptions' alone, or a file
  // left in a user's directory would change every result without a word.
  const Problem p = load_problem_from_string(kPass, "pass");
  const ShootingTranscription tr(p, hard_grid(p, 20));
  const NlpSolution reference = cold_hard_solve(p, tr);
  REQUIRE(reference.converged());
  REQUIRE(reference.iterations > 3);

  const std::filesystem::path dir = test::cli::fresh_dir("ipopt_opt");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\nprint_level 0\n";
  // Back to the old working directory, and the scratch directory gone, however the solve ends.
  struct InDirectory {
    std::filesystem::path before = std::filesystem::current_path(), dir;
    explicit InDirectory(std::filesystem::path d) : dir(std::move(d)) { std::filesystem::current_path(dir); }
    ~InDirectory() {
      std::filesystem::current_path(before);
      std::filesystem::remove_all(dir);
    }
  };
  NlpSolution beside;
  {
    const InDirectory in(dir);
    beside = cold_hard_solve(p, tr);
  }
  INFO(beside.message);
  CHECK(beside.iterations == reference.iterations);
  CHECK(beside.z == reference.z);
}
