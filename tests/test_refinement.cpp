// The refinement stage: the transcription's derivatives against central differences, a closed-form
// minimum time, and the paper's problem converged from the paper's own direct solution.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <span>

#include "ocp_group/evaluation/direct_evaluator.hpp"
#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/models/model_registry.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/solve.hpp"
#include "ocp_group/refinement/nlp_solver.hpp"
#include "ocp_group/search/route_class.hpp"
#include "ocp_group/refinement/refinement_stage.hpp"
#include "ocp_group/refinement/rollout_starts.hpp"
#include "ocp_group/refinement/hard_refinement.hpp"
#include "ocp_group/evaluation/verification.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

// The paper's problem's starts of the screening tests: the paper's own route (its direct search
// vector, J 2.04975) and the two straight lines at t_f 1.8.
std::vector<StartGuess> paper_route_and_lines(const Problem& p) {
  const DirectEvaluator ev(p);
  RouteArchive::Entry paper{"paper", 2.04975, Eigen::Map<const Eigen::VectorXd>(test::kPaperDirect.data(), 45)};
  std::vector<StartGuess> candidates = candidates_from_archive(ev, {paper});
  for (auto& c : straight_line_candidates(p, 1.8)) candidates.push_back(std::move(c));
  return candidates;
}

// A point where every term is active: a random perturbation of the straight-line guess, which runs
// through both obstacles and brings the robots within d of each other.
Eigen::VectorXd active_point(const ShootingTranscription& tr, unsigned seed) {
  const Problem& p = tr.problem();
  const int n = p.group.state_size(), m = p.group.control_size(), N = tr.intervals();
  std::srand(seed);
  Eigen::VectorXd z(tr.variable_count());
  const Eigen::VectorXd x0 = p.group.initial_state(), xf = p.group.target_state();
  for (int k = 0; k <= N; ++k)
    z.segment(tr.state_index(k), n) = x0 + (xf - x0) * (double(k) / N) + 0.3 * Eigen::VectorXd::Random(n);
  for (int k = 0; k < N; ++k) z.segment(tr.control_index(k), m) = 8.0 * Eigen::VectorXd::Random(m);
  z[tr.time_index()] = 1.9;
  return z;
}

// Shares of a non-uniform grid: from 0.5 to 1.5 times the uniform one, summing to 1.
std::vector<double> uneven_fractions(int intervals) {
  std::vector<double> w(intervals);
  double sum = 0.0;
  for (int k = 0; k < intervals; ++k) sum += (w[k] = 1.0 + 0.5 * std::sin(1.7 * k + 0.3));
  for (double& x : w) x /= sum;
  return w;
}

// A working set (TranscriptionSettings::point_constraints) that leaves out a third of the
// constraints, different ones at each point, and one point's every constraint.
std::vector<std::vector<int>> sparse_working_set(int intervals, int per_point) {
  std::vector<std::vector<int>> kept(2 * intervals - 1);
  for (int q = 1; q < static_cast<int>(kept.size()); ++q)
    for (int c = 0; c < per_point; ++c)
      if ((q + c) % 3 != 0) kept[q].push_back(c);
  return kept;
}

Problem paper_with(ConstraintMode mode, int intervals, bool check_points = false, bool uneven = false,
                   bool working_set = false) {
  Problem p = paper_problem();
  p.refine.transcription.mode = mode;
  p.refine.transcription.intervals = intervals;
  if (uneven) p.refine.transcription.interval_fractions = uneven_fractions(intervals);
  p.refine.transcription.margin = mode == ConstraintMode::kHard ? 0.05 : 0.0;
  if (check_points) {
    // Extra rows: two constraints sharing one fraction (one integration), an obstacle and the pair
    // (the last constraint) elsewhere, and two points of one interval.
    const int pair = 2 * static_cast<int>(p.group.obstacles().size());
    p.refine.transcription.check_points = {{0, 0.25, 0}, {0, 0.25, pair}, {2, 0.1, 1}, {2, 0.8, pair}, {3, 0.6, 0}};
  }
  if (working_set) p.refine.transcription.point_constraints = sparse_working_set(intervals, p.group.constraint_count());
  return p;
}

// The variants every derivative test runs: soft, hard, hard with extra check points, hard on a
// working set of the point rows. Each also on a non-uniform grid (TranscriptionSettings::interval_fractions).
struct Variant {
  const char* name;
  ConstraintMode mode;
  bool check_points;
  bool uneven = false;
  bool working_set = false;
};
constexpr Variant kVariants[] = {{"soft", ConstraintMode::kSoft, false},
                                 {"hard", ConstraintMode::kHard, false},
                                 {"hard with check points", ConstraintMode::kHard, true},
                                 {"hard, working set", ConstraintMode::kHard, false, false, true},
                                 {"soft, non-uniform grid", ConstraintMode::kSoft, false, true},
                                 {"hard with check points, non-uniform grid", ConstraintMode::kHard, true, true},
                                 {"hard with check points and a working set, non-uniform grid", ConstraintMode::kHard,
                                  true, true, true}};

// Single differential-drive robot, no obstacles: the minimum time is (D + |Δ1| + |Δ2|)/u_max with
// the turns to and from the line of travel (forward or backward, whichever turns less): with
// |u_i| ≤ u_max the speed and turn rate satisfy |v| + |ω| ≤ u_max, the path needs length ≥ D and
// its heading must reach the chord's direction and come back, so that sum bounds T from below, and
// rotate–drive–rotate attains it.
double rotate_drive_rotate(double x, double y, double theta0, double theta1, double u_max) {
  auto wrap = [](double a) { return std::remainder(a, 2 * std::numbers::pi); };
  const double chord = std::atan2(y, x), D = std::hypot(x, y);
  double best = std::numeric_limits<double>::infinity();
  for (double dir : {chord, chord + std::numbers::pi})
    best = std::min(best, D + std::abs(wrap(dir - theta0)) + std::abs(wrap(theta1 - dir)));
  return best / u_max;
}

}  // namespace

TEST_CASE("transcription gradient and Jacobian match central differences", "[refine]") {
  for (const Variant& variant : kVariants) {
    DYNAMIC_SECTION(variant.name) {
      const Problem p = paper_with(variant.mode, 12, variant.check_points, variant.uneven, variant.working_set);
      const ShootingTranscription tr(p, p.refine.transcription);
      const Eigen::VectorXd z = active_point(tr, 3);
      double f = 0.0;
      Eigen::VectorXd grad, g;
      std::vector<double> jac;
      REQUIRE(tr.evaluate(z, &f, &grad, &g, &jac));
      double p_phi = 0.0, p_chi = 0.0;
      tr.penalty_integrals(z, &p_phi, &p_chi);
      REQUIRE(p_phi > 0.0);
      REQUIRE(p_chi > 0.0);
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(tr.constraint_count(), tr.variable_count());
      for (std::size_t e = 0; e < jac.size(); ++e) J(tr.jacobian_structure()[e].row, tr.jacobian_structure()[e].col) += jac[e];
      double worst_grad = 0.0, worst_jac = 0.0;
      for (int i = 0; i < tr.variable_count(); ++i) {
        const double h = 1e-6 * std::max(1.0, std::abs(z[i]));
        Eigen::VectorXd zp = z, zm = z, gp, gm;
        zp[i] += h;
        zm[i] -= h;
        double fp = 0.0, fm = 0.0;
        tr.evaluate(zp, &fp, nullptr, &gp, nullptr);
        tr.evaluate(zm, &fm, nullptr, &gm, nullptr);
        worst_grad = std::max(worst_grad, std::abs((fp - fm) / (2 * h) - grad[i]));
        worst_jac = std::max(worst_jac, ((gp - gm) / (2 * h) - J.col(i)).cwiseAbs().maxCoeff());
      }
      // Central differences of smooth terms at h = 1e-6: truncation ~h², round-off ~1e-16·|g|/h.
      CHECK(worst_grad < 1e-6);
      CHECK(worst_jac < 1e-5);
    }
  }
}

// The transcription's Hessian at z, random multipliers, against central differences of the
// Lagrangian gradient built from the forward-sensitivity gradient and Jacobian.
void check_hessian_against_differences(const ShootingTranscription& tr, const Eigen::VectorXd& z) {
  Eigen::VectorXd lambda = Eigen::VectorXd::Random(tr.constraint_count());
  const double sigma = 0.7;
  std::vector<double> h;
  tr.hessian(z, sigma, lambda.data(), h);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(tr.variable_count(), tr.variable_count());
  for (std::size_t e = 0; e < h.size(); ++e) {
    const auto [r, c] = tr.hessian_structure()[e];
    REQUIRE(r >= c);  // lower triangle
    H(r, c) += h[e];
    if (r != c) H(c, r) += h[e];
  }
  auto lagrangian_gradient = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd grad;
    std::vector<double> jac;
    tr.evaluate(x, nullptr, &grad, nullptr, &jac);
    Eigen::VectorXd out = sigma * grad;
    for (std::size_t e = 0; e < jac.size(); ++e)
      out[tr.jacobian_structure()[e].col] += lambda[tr.jacobian_structure()[e].row] * jac[e];
    return out;
  };
  double worst = 0.0, scale = 0.0;
  for (int i = 0; i < tr.variable_count(); ++i) {
    const double step = 1e-5 * std::max(1.0, std::abs(z[i]));
    Eigen::VectorXd zp = z, zm = z;
    zp[i] += step;
    zm[i] -= step;
    const Eigen::VectorXd column = (lagrangian_gradient(zp) - lagrangian_gradient(zm)) / (2 * step);
    worst = std::max(worst, (column - H.col(i)).cwiseAbs().maxCoeff());
    scale = std::max(scale, column.cwiseAbs().maxCoeff());
  }
  INFO("worst " << worst << " of " << scale);
  CHECK(worst < 1e-4 * scale);
  CHECK(scale > 1.0);  // the point is one where the terms are active
}

// The Hessian's per-interval gradients come from the adjoint sweep, the gradient and Jacobian here
// from forward sensitivities: two independent derivations of the same derivatives.
// The five-robot circle swap meets in the middle: some intervals have every pair in contact,
// others none, so the soft Hessian's columns that skip the robots out of reach are checked too.
TEST_CASE("transcription Hessian matches differences of the Lagrangian gradient", "[refine]") {
  for (int robots : {2, 5})
  for (const Variant& variant : kVariants) {
  if (robots == 5 && (variant.check_points || variant.uneven)) continue;
  DYNAMIC_SECTION(robots << " robots, " << variant.name) {
  const ConstraintMode mode = variant.mode;
  Problem p = robots == 2 ? paper_with(mode, 6, variant.check_points, variant.uneven, variant.working_set)
                          : circle_swap_problem(robots);
  if (robots != 2) {
    p.refine.transcription.mode = mode;
    p.refine.transcription.intervals = 8;
    p.refine.transcription.margin = mode == ConstraintMode::kHard ? 0.05 : 0.0;
    if (variant.working_set)
      p.refine.transcription.point_constraints = sparse_working_set(8, p.group.constraint_count());
  }
  const ShootingTranscription tr(p, p.refine.transcription);
  const Eigen::VectorXd z = active_point(tr, 5);
  if (robots != 2) {
    // Some intervals with pairs in contact, some with none (the swap meets at the circle's centre).
    int near = 0, far = 0;
    for (int k = 0; k < tr.intervals(); ++k) {
      const double closest = [&] {
        double best = 1e300;
        const Eigen::VectorXd x = z.segment(tr.state_index(k), p.group.state_size());
        for (int j = 0; j < robots; ++j) best = std::min(best, p.group.nearest_robot_distance(x.data(), j));
        return best;
      }();
      (closest < p.group.min_distance() ? near : far) += 1;
    }
    REQUIRE(near > 0);
    REQUIRE(far > 0);
  }
  check_hessian_against_differences(tr, z);
  }
  }
}

// Robots of two models (3 and 4 states) in one group, crossing at the centre: the Hessian's columns
// stepped a group of robots at a time (robots that share no partner) step each robot's own
// variables only, whatever its size.
TEST_CASE("transcription Hessian of a group of two models matches differences", "[refine]") {
  const auto model = [](const char* name) { return ModelRegistry::instance().find(name); };
  const Eigen::Vector2d lo(-5, -5), hi(5, 5);
  const Group mixed({{"a", model("differential_drive"), Eigen::Vector3d(0, 0, 0.7), Eigen::Vector3d(6, 6, 0.7), lo, hi},
                     {"b", model("double_integrator"), Eigen::Vector4d(6, 0, 0, 0), Eigen::Vector4d(0, 6, 0, 0), lo, hi},
                     {"c", model("double_integrator"), Eigen::Vector4d(0, 6, 0, 0), Eigen::Vector4d(6, 0, 0, 0), lo, hi},
                     {"d", model("differential_drive"), Eigen::Vector3d(6, 6, 3.9), Eigen::Vector3d(0, 0, 3.9), lo, hi}},
                    {{3.0, 1.0, 0.8}}, 1.5);
  for (const ConstraintMode mode : {ConstraintMode::kSoft, ConstraintMode::kHard}) {
    DYNAMIC_SECTION((mode == ConstraintMode::kSoft ? "soft" : "hard")) {
      Problem p = circle_swap_problem(4);
      p.group = mixed;
      p.refine.transcription.mode = mode;
      p.refine.transcription.intervals = 6;
      const ShootingTranscription tr(p, p.refine.transcription);
      check_hessian_against_differences(tr, active_point(tr, 11));
    }
  }
}

// The working set only leaves rows out: a kept row is the full transcription's row of the same
// constraint (value and Jacobian), and the Hessian is the full one's with the left-out rows'
// multipliers zero, bit for bit (the sums run in the same order).
TEST_CASE("a working set of the hard rows is the full transcription without the rows it leaves out", "[refine]") {
  for (int robots : {2, 5}) {
    DYNAMIC_SECTION(robots << " robots") {
      Problem p = robots == 2 ? paper_with(ConstraintMode::kHard, 6, true) : circle_swap_problem(robots);
      p.refine.transcription.mode = ConstraintMode::kHard;
      p.refine.transcription.intervals = 6;
      TranscriptionSettings sparse = p.refine.transcription;
      sparse.point_constraints = sparse_working_set(6, p.group.constraint_count());
      const ShootingTranscription full(p, p.refine.transcription), part(p, sparse);
      const ConstraintRows &fr = full.rows(), &pr = part.rows();
      int kept = 0;
      for (const auto& list : sparse.point_constraints) kept += static_cast<int>(list.size());
      CHECK(part.constraint_count() == full.constraint_count() - (11 * fr.per_point - kept));
      CHECK(pr.point_rows(0) == 0);  // the first point keeps nothing
      const Eigen::VectorXd z = active_point(full, 3);
      Eigen::VectorXd gf, gp;
      std::vector<double> jf, jp;
      REQUIRE(full.evaluate(z, nullptr, nullptr, &gf, &jf));
      REQUIRE(part.evaluate(z, nullptr, nullptr, &gp, &jp));
      // Full row of each part row; defects, terminal rows and check points map one to one.
      std::vector<int> row_of(part.constraint_count());
      for (int r = 0; r < pr.nodes; ++r) row_of[r] = r;
      for (int q = 0; q < 11; ++q) {
        const std::span<const int> at = pr.constraints_at(q);
        for (std::size_t i = 0; i < at.size(); ++i) row_of[pr.first[q] + i] = fr.first[q] + at[i];
      }
      for (int i = 0; i < static_cast<int>(sparse.check_points.size()); ++i) row_of[pr.extra_row(i)] = fr.extra_row(i);
      Eigen::MatrixXd Jf = Eigen::MatrixXd::Zero(full.constraint_count(), full.variable_count());
      Eigen::MatrixXd Jp = Eigen::MatrixXd::Zero(part.constraint_count(), part.variable_count());
      for (std::size_t e = 0; e < jf.size(); ++e) Jf(full.jacobian_structure()[e].row, full.jacobian_structure()[e].col) += jf[e];
      for (std::size_t e = 0; e < jp.size(); ++e) Jp(part.jacobian_structure()[e].row, part.jacobian_structure()[e].col) += jp[e];
      Eigen::VectorXd lambda_full = Eigen::VectorXd::Zero(full.constraint_count());
      const Eigen::VectorXd lambda = Eigen::VectorXd::Random(part.constraint_count());
      for (int r = 0; r < part.constraint_count(); ++r) {
        CHECK(gp[r] == gf[row_of[r]]);
        CHECK(Jp.row(r) == Jf.row(row_of[r]));
        lambda_full[row_of[r]] = lambda[r];
      }
      std::vector<double> hf, hp;
      full.hessian(z, 0.7, lambda_full.data(), hf);
      part.hessian(z, 0.7, lambda.data(), hp);
      CHECK(hf == hp);
    }
  }
}

TEST_CASE("a working set that does not fit its grid or its group is refused", "[refine]") {
  Problem p = paper_with(ConstraintMode::kHard, 6);
  const int per_point = p.group.constraint_count();
  TranscriptionSettings ts = p.refine.transcription;
  std::string why;
  ts.point_constraints = sparse_working_set(6, per_point);
  CHECK(ts.IsValid(&why));
  ts.point_constraints.pop_back();
  CHECK_FALSE(ts.IsValid(&why));
  CHECK(why.find("one list per node and midpoint (11), got 10") != std::string::npos);
  ts.point_constraints = sparse_working_set(6, per_point);
  ts.point_constraints[3] = {2, 1};
  CHECK_FALSE(ts.IsValid(&why));
  CHECK(why.find("increasing") != std::string::npos);
  ts.point_constraints[3] = {1, 1};
  CHECK_FALSE(ts.IsValid(&why));
  ts.point_constraints[3] = {-1, 1};
  CHECK_FALSE(ts.IsValid(&why));
  ts.point_constraints[3] = {0, per_point};
  CHECK(ts.IsValid(&why));  // the group's size is the transcription's to check
  CHECK_THROWS_AS(ShootingTranscription(p, ts), std::invalid_argument);
}

TEST_CASE("a uniform grid given as its interval fractions is the uniform grid, bit for bit", "[refine]") {
  for (const Variant& variant : kVariants) {
    if (variant.uneven) continue;
    DYNAMIC_SECTION(variant.name) {
      const Problem p = paper_with(variant.mode, 12, variant.check_points);
      TranscriptionSettings given = p.refine.transcription;
      given.interval_fractions.assign(12, 1.0 / 12);
      const ShootingTranscription a(p, p.refine.transcription), b(p, given);
      CHECK(b.uniform());
      const Eigen::VectorXd z = active_point(a, 3);
      double fa = 0.0, fb = 0.0;
      Eigen::VectorXd ga, gb, ca, cb;
      std::vector<double> ja, jb, ha, hb;
      REQUIRE(a.evaluate(z, &fa, &ga, &ca, &ja));
      REQUIRE(b.evaluate(z, &fb, &gb, &cb, &jb));
      CHECK(fa == fb);
      CHECK(ga == gb);
      CHECK(ca == cb);
      CHECK(ja == jb);
      const Eigen::VectorXd lambda = Eigen::VectorXd::Random(a.constraint_count());
      a.hessian(z, 0.7, lambda.data(), ha);
      b.hessian(z, 0.7, lambda.data(), hb);
      CHECK(ha == hb);
      CHECK(trajectory_of(a, z).rows == trajectory_of(b, z).rows);
    }
  }
}

TEST_CASE("a non-uniform grid's intervals last t_f times their fractions", "[refine]") {
  const Problem p = paper_with(ConstraintMode::kSoft, 12, false, true);
  const ShootingTranscription tr(p, p.refine.transcription);
  CHECK_FALSE(tr.uniform());
  const Eigen::VectorXd z = active_point(tr, 3);
  const Trajectory t = trajectory_of(tr, z);
  const std::vector<double> w = uneven_fractions(12);
  double at = 0.0;
  for (int k = 0; k < 12; ++k) {
    CHECK(t.rows[k][0] == Approx(at * z[tr.time_index()]).margin(1e-14));
    at += w[k];
  }
  CHECK(t.rows.back()[0] == z[tr.time_index()]);
  // A grid whose nodes include the coarse one's: the prolonged point closes every defect the coarse
  // point closed, up to the two grids' integration difference.
  TranscriptionSettings halves = p.refine.transcription;
  halves.intervals = 24;
  halves.interval_fractions.clear();
  for (double x : w) halves.interval_fractions.insert(halves.interval_fractions.end(), {0.5 * x, 0.5 * x});
  const ShootingTranscription fine(p, halves);
  const Eigen::VectorXd zf = prolong(tr, z, fine);
  for (int k = 0; k <= 12; ++k)
    CHECK(zf.segment(fine.state_index(2 * k), p.group.state_size()) == z.segment(tr.state_index(k), p.group.state_size()));
  for (int k = 0; k < 24; ++k)
    CHECK(zf.segment(fine.control_index(k), p.group.control_size()) == z.segment(tr.control_index(k / 2), p.group.control_size()));
  Eigen::VectorXd gf;
  fine.evaluate(zf, nullptr, nullptr, &gf, nullptr);
  const int n = p.group.state_size();
  for (int k = 0; k < 24; k += 2) CHECK(gf.segment(k * n, n).cwiseAbs().maxCoeff() < 1e-12);  // the new nodes
}

TEST_CASE("interval fractions are validated", "[refine][validation]") {
  TranscriptionSettings ts;
  ts.intervals = 4;
  std::string why;
  ts.interval_fractions = {0.25, 0.25, 0.5};
  CHECK_FALSE(ts.IsValid(&why));
  CHECK(why.find("one per interval") != std::string::npos);
  ts.interval_fractions = {0.5, 0.5, -0.25, 0.25};
  CHECK_FALSE(ts.IsValid(&why));
  CHECK(why.find("> 0") != std::string::npos);
  ts.interval_fractions = {0.25, 0.25, 0.25, 0.3};
  CHECK_FALSE(ts.IsValid(&why));
  CHECK(why.find("sum to 1") != std::string::npos);
  ts.interval_fractions = {0.1, 0.2, 0.3, 0.4};
  CHECK(ts.IsValid(&why));
}

TEST_CASE("single robot in free space refines to the rotate-drive-rotate minimum time", "[refine]") {
  Problem p = paper_problem();
  Robot r = p.group.robot(0);
  r.target = Eigen::Vector3d(6.0, 3.0, 0.5);
  p.group = Group({r}, {}, 0.0);
  p.refine.transcription.intervals = 60;
  const double T = rotate_drive_rotate(6.0, 3.0, 0.0, 0.5, 10.0);
  // A crude guess: the straight line, no control, twice the time.
  const ShootingTranscription tr(p, p.refine.transcription);
  Trajectory guess;
  guess.state_size = 3;
  guess.control_size = 2;
  for (int i = 0; i <= 10; ++i) {
    const double s = i / 10.0;
    guess.rows.push_back({2 * T * s, 6.0 * s, 3.0 * s, 0.5 * s, 1.0, 1.0});
  }
  const NlpSolution out = solve_transcription(tr, guess_from_trajectory(tr, guess), p.refine.nlp_options());
  INFO(out.message);
  REQUIRE(out.converged());
  // Piecewise-constant controls on 60 intervals reproduce bang-bang spins and a straight run up to
  // the switching times' placement on the grid: within 1 % of T.
  CHECK(out.t_f == Approx(T).epsilon(0.01));
  CHECK(out.t_f >= T - 1e-6);  // never below the bound
  const auto control = recorded_controls(trajectory_of(tr, out.z));
  Evaluation e;
  e.t_f = out.t_f;
  e.J = out.J;
  const Verification v = verify_controls(p, *control, e);
  CHECK(v.terminal_error < p.cost.epsilon);
}

TEST_CASE("the paper's direct solution refines into its basin's local optimum, soft and hard", "[refine]") {
  for (ConstraintMode mode : {ConstraintMode::kSoft, ConstraintMode::kHard}) {
    DYNAMIC_SECTION(to_string(mode)) {
      Problem p = paper_problem();
      p.integrator.kind = IntegratorKind::kRk4;
      p.refine.transcription.mode = mode;
      const DirectEvaluator ev(p);
      RouteArchive::Entry start{"paper", 2.04975, Eigen::Map<const Eigen::VectorXd>(test::kPaperDirect.data(), 45)};
      const RefinementReport r = refine_candidates(p, candidates_from_archive(ev, {start}), p.refine);
      REQUIRE(r.starts.size() == 1);
      const StartResult& s = r.starts[0];
      INFO(s.nlp.message << "; verified J " << s.verification.J << " t_f " << s.verification.t_f);
      REQUIRE(s.nlp.converged());
      REQUIRE(s.feasible);
      REQUIRE(r.winner == 0);
      CHECK(s.verification.consistent());
      // This route's local optimum (measured at N = 80 and 160: soft 1.91185 / 1.91180, hard
      // 1.91421 / 1.91416): well below the paper's 2.04, above the global 1.7445 of another route.
      if (mode == ConstraintMode::kSoft) {
        CHECK(s.verification.J == Approx(1.9119).margin(2e-3));
      } else {
        CHECK(s.verification.t_f == Approx(1.9142).margin(3e-3));
        // Kept in continuous time to the hard tolerance (hard_refinement.hpp), without a margin.
        CHECK(s.verification.min_obstacle_clearance >= -kHardClearanceTolerance);
        CHECK(s.verification.min_robot_distance >= p.group.min_distance() - kHardClearanceTolerance);
      }
    }
  }
}

TEST_CASE("straight-line starts follow their paths and converge on a coarse grid", "[refine]") {
  const Problem p = paper_problem();
  const std::vector<StartGuess> starts = straight_line_candidates(p, 1.8);
  REQUIRE(starts.size() == 2);
  for (const StartGuess& c : starts) {
    DYNAMIC_SECTION(c.route) {
      // Headings along the travel and fitted controls: the interior samples step by what their
      // controls drive (to the midpoint rule's O(h³) and the bend's curvature), where zero
      // controls, the old guess, left the robots standing and the coarse NLP without a direction
      // to move them (IPOPT's restoration failed at its first iteration).
      const auto& rows = c.trajectory.rows;
      const int n = p.group.state_size(), m = p.group.control_size();
      double worst = 0.0;
      for (std::size_t i = 1; i + 2 < rows.size(); ++i) {
        const double h = rows[i + 1][0] - rows[i][0];
        for (int j = 0; j < p.group.robot_count(); ++j) {
          const RobotModel& model = *p.group.robot(j).model;
          const int off = p.group.state_offset(j), cu = p.group.control_offset(j);
          Eigen::Vector3d mid, f;
          for (int k = 0; k < 3; ++k) mid[k] = 0.5 * (rows[i][1 + off + k] + rows[i + 1][1 + off + k]);
          model.dynamics(mid.data(), &rows[i][1 + n + cu], f.data());
          for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(rows[i][1 + off + k] + h * f[k] - rows[i + 1][1 + off + k]));
          for (int k = 0; k < m / 2; ++k) CHECK(std::abs(rows[i][1 + n + cu + k]) <= 10.0);
        }
      }
      CHECK(worst < 1e-3);
      TranscriptionSettings ts = p.refine.transcription;
      ts.intervals = 20;
      ShootingTranscription tr(p, ts);
      const NlpSolution r = solve_transcription(tr, guess_from_trajectory(tr, c.trajectory), p.refine.nlp_options());
      INFO(r.message);
      REQUIRE(r.converged());
      // The coarse grid's J of the best route (1.7575 measured; 1.7449 at N = 80).
      CHECK(r.J == Approx(1.7575).margin(5e-3));
    }
  }
}

TEST_CASE("priority starts send one robot straight through and hold it at its target", "[refine]") {
  const Problem p = load_problem(test::source_path("data/three_robot_crossing.yaml"));
  const std::vector<StartGuess> starts = straight_line_candidates(p, 2.0, true);
  REQUIRE(starts.size() == 2 + 3);
  CHECK(starts[0].route == "keep_left");
  CHECK(starts[1].route == "keep_right");
  const Eigen::VectorXd xf = p.group.target_state();
  for (int j = 0; j < 3; ++j) {
    const StartGuess& c = starts[2 + j];
    CHECK(c.route == "priority_" + p.group.robot(j).name);
    const int off = p.group.state_offset(j);
    for (const auto& row : c.trajectory.rows) {
      // On its straight line (no bend) all the way, and at its target from 2/3 of t_f on.
      const double ax = p.group.initial_state()[off], ay = p.group.initial_state()[off + 1];
      const double cross = (row[1 + off] - ax) * (xf[off + 1] - ay) - (row[1 + off + 1] - ay) * (xf[off] - ax);
      CHECK(std::abs(cross) < 1e-9);
      if (row[0] >= 2.0 * 2.0 / 3.0 + 1e-9) CHECK(row[1 + off] == Approx(xf[off]).margin(1e-12));
    }
  }
  CHECK(straight_line_candidates(p, 2.0).size() == 2);
}

// The screening's probe (refine.screen_probe_iterations): every start gets the probe's iterations,
// then the two best by J of those it left unfinished are solved again from their guesses, the very
// solves of a screening without the probe.
TEST_CASE("the screening's probe solves its best unfinished starts again, as a full screening does", "[refine]") {
  Problem p = paper_problem();
  std::vector<StartGuess> candidates = paper_route_and_lines(p);
  for (auto& c : rollout_candidates(p, 3, 1)) candidates.push_back(std::move(c));
  p.refine.screen_limit = 0;  // every start
  p.refine.screen_probe_iterations = 0;
  const RefinementReport full = refine_candidates(p, candidates, p.refine);
  constexpr int kProbe = 12;
  p.refine.screen_probe_iterations = kProbe;
  const RefinementReport probed = refine_candidates(p, candidates, p.refine);
  REQUIRE(full.starts.size() == probed.starts.size());
  REQUIRE(full.screened == static_cast<int>(candidates.size()));
  CHECK(probed.screened == full.screened);  // a rerun is not a start more
  int longer = 0, reruns = 0, probe_only = 0;
  for (std::size_t i = 0; i < full.starts.size(); ++i) {
    const NlpSolution& f = full.starts[i].screen;
    const NlpSolution& q = probed.starts[i].screen;
    INFO(candidates[i].route << ": full " << f.iterations << " iterations, J " << f.J << "; probed " << q.iterations
                             << ", J " << q.J);
    if (f.iterations <= kProbe) {
      // Finished within the probe: the same solve.
      CHECK(q.iterations == f.iterations);
      CHECK(q.J == f.J);
      continue;
    }
    ++longer;
    if (q.iterations == kProbe && q.status == NlpStatus::kIterationLimit) {
      ++probe_only;
    } else {
      ++reruns;  // solved again from its guess: bit for bit the full screening's solve
      CHECK(q.iterations == f.iterations);
      CHECK(q.J == f.J);
      CHECK(q.status == f.status);
    }
  }
  REQUIRE(longer >= 3);  // the test needs the probe to leave more unfinished than it solves again
  CHECK(reruns == 2);
  CHECK(probe_only == longer - 2);
  // The winner's optimum is the full screening's: the same to IPOPT's tolerance (its full-grid solve
  // may start from where a probe left a start, 1e-7 away in J here; another basin is 1e-2 away).
  REQUIRE(full.winner >= 0);
  REQUIRE(probed.winner >= 0);
  CHECK(probed.starts[probed.winner].verification.J == Approx(full.starts[full.winner].verification.J).epsilon(1e-6));
  // No probe when it is not below the screening's own budget.
  p.refine.screen_probe_iterations = p.refine.screen_iterations;
  const RefinementReport unprobed = refine_candidates(p, candidates, p.refine);
  for (std::size_t i = 0; i < full.starts.size(); ++i) CHECK(unprobed.starts[i].screen.iterations == full.starts[i].screen.iterations);
}

TEST_CASE("screening on a coarse grid finds the full grid's best start", "[refine]") {
  Problem p = paper_problem();
  std::vector<StartGuess> candidates = paper_route_and_lines(p);
  p.refine.finalists = 1;
  const RefinementReport screened = refine_candidates(p, candidates, p.refine);
  p.refine.screen_intervals = p.refine.transcription.intervals;  // no screening: every start on the full grid
  const RefinementReport full = refine_candidates(p, candidates, p.refine);
  REQUIRE(screened.screen_intervals == 20);
  REQUIRE(full.screen_intervals == 0);
  REQUIRE(screened.winner >= 0);
  REQUIRE(full.winner >= 0);
  const StartResult& a = screened.starts[screened.winner];
  const StartResult& b = full.starts[full.winner];
  // The paper's route (1.9119 at N = 80) is screened out; a straight line's 1.7449 wins both ways.
  CHECK(screened.starts[0].screen.converged());
  CHECK(screened.starts[0].screen.J > 1.9);
  CHECK_FALSE(screened.starts[0].finalist);
  CHECK(screened.starts[0].nlp.status == NlpStatus::kNotRun);
  CHECK(screened.winner != 0);
  CHECK(a.verification.J == Approx(b.verification.J).margin(1e-5));
  CHECK(a.verification.J == Approx(1.7449).margin(1e-3));
  int finalists = 0, full_solves = 0;
  for (const StartResult& s : screened.starts) finalists += s.finalist;
  for (const StartResult& s : full.starts) full_solves += s.finalist;
  CHECK(finalists == 1);
  CHECK(full_solves == 3);
  CHECK(full.screening_stop == "not screened; every start solved");
  // Unscreened, the full-grid solves are the screening: they stop at its limit once one reached the
  // targets.
  p.refine.screen_limit = 2;
  const RefinementReport limited = refine_candidates(p, candidates, p.refine);
  int limited_solves = 0;
  for (const StartResult& s : limited.starts) limited_solves += s.finalist;
  CHECK(limited_solves == 2);
  CHECK(limited.screening_stop.find("refine.screen_limit") != std::string::npos);
  REQUIRE(limited.winner >= 0);
  // The finalist starts from its coarse solution: a few iterations, not a cold start's.
  CHECK(a.nlp.iterations < 30);
}

TEST_CASE("route classes tell the two sides of an obstacle apart", "[refine]") {
  const Problem p = paper_problem();
  Group one({p.group.robot(0)}, {{5.0, 5.0, 1.0}}, 0.0);
  Trajectory below, above;
  for (int i = 0; i <= 20; ++i) {
    const double s = i / 20.0, bump = 4.0 * std::sin(std::numbers::pi * s);
    below.rows.push_back({s, 10 * s, 10 * s - bump, 0.0, 0.0, 0.0});
    above.rows.push_back({s, 10 * s, 10 * s + bump, 0.0, 0.0, 0.0});
  }
  CHECK(route_class(one, below) != route_class(one, above));
  RouteArchive archive;
  CHECK(archive.offer(route_class(one, below), 3.0, Eigen::VectorXd::Zero(1)));
  CHECK_FALSE(archive.offer(route_class(one, below), 4.0, Eigen::VectorXd::Zero(1)));
  CHECK(archive.offer(route_class(one, above), 2.0, Eigen::VectorXd::Ones(1)));
  const auto best = archive.best(5);
  REQUIRE(best.size() == 2);
  CHECK(best[0].value == 2.0);
  CHECK(best[1].value == 3.0);
}

TEST_CASE("data/single_robot.yaml: the hybrid solve reaches the closed-form minimum time", "[refine][data]") {
  Problem p = load_problem(test::source_path("data/single_robot.yaml"));
  p.optimizer.threads = 2;
  p.refine.search_generations = 8;  // a basin is all the search must find here
  const Solution s = solve(p, Method::kDirect);
  INFO(s.FullReport());
  REQUIRE(s.status == SolutionStatus::kLocallyOptimal);
  const double T = rotate_drive_rotate(6.0, 3.0, 0.0, 0.5, 10.0);  // 0.72082
  CHECK(s.evaluation.t_f == Approx(T).epsilon(2e-3));
  // The verification stops once Σδ < ε, possibly a grid step sooner; it adds that Σδ to J.
  CHECK(s.verification.J == Approx(T).margin(p.cost.epsilon + p.integrator.stop_check_dt));
}

// A small obstacle on the straight line: its penalty μ²(φ) is at most r⁴, so the soft J's optimum
// drives through it. That answer is reported as what it is, constraints_violated, not replaced by
// the search's worse one; the hard problem goes round.
TEST_CASE("a soft optimum that cuts through a small obstacle is reported as constraints_violated", "[refine]") {
  const std::string yaml = test::one_robot_past_obstacle("[3, 0.05]", 0.3);
  Problem p = load_problem_from_string(yaml, "small-obstacle");
  p.optimizer.threads = 2;
  p.refine.search_generations = 8;
  p.refine.hard_fallback = false;  // --constraints soft: the soft J alone
  const Solution soft = solve(p, Method::kDirect);
  INFO(soft.FullReport());
  REQUIRE(soft.refined);
  CHECK(soft.status == SolutionStatus::kConstraintsViolated);
  CHECK_THAT(soft.message, Catch::Contains("--constraints hard"));
  CHECK(soft.verification.min_obstacle_clearance < -0.2);
  CHECK(soft.verification.J == Approx(0.6).margin(2e-2));  // straight through: D/u_max = 0.6 s
  p.refine.transcription.mode = ConstraintMode::kHard;
  const Solution hard = solve(p, Method::kDirect);
  INFO(hard.FullReport());
  CHECK(hard.status == SolutionStatus::kLocallyOptimal);
  CHECK(hard.verification.min_obstacle_clearance >= -kHardClearanceTolerance);
  CHECK(hard.verification.t_f > soft.verification.t_f);
  // The default run (fallback on) goes on from the soft optimum to the hard problem and keeps it.
  p.refine.transcription.mode = ConstraintMode::kSoft;
  p.refine.hard_fallback = true;
  std::vector<std::string> lines;
  const Solution fallback = solve(p, Method::kDirect, {}, {}, nullptr, [&](const std::string& l) { lines.push_back(l); });
  INFO(fallback.FullReport());
  CHECK(fallback.refinement.hard_fallback);
  // Each solve of the fallback is a progress line, the first from the soft optimum.
  const auto said = [&](const std::string& what) {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
  };
  CHECK(said("the soft optimum breaks the constraint tolerance"));
  CHECK(said("hard solve from the soft optimum: t_f = "));
  CHECK(fallback.status == SolutionStatus::kLocallyOptimal);
  CHECK(fallback.verification.min_obstacle_clearance >= -kHardClearanceTolerance);
  CHECK(fallback.verification.t_f == Approx(hard.verification.t_f).margin(1e-3));
  CHECK(fallback.refinement.soft_winner >= 0);
  CHECK(fallback.refinement.starts[fallback.refinement.soft_winner].verification.constraints.violated());
}

TEST_CASE("a start that screens as a tie of a finalist that broke the tolerance is not converged again", "[refine]") {
  // One robot straight through a small obstacle: the soft optimum cuts it beyond the tolerance.
  const Problem p = load_problem_from_string(test::one_robot_past_obstacle("[3, 0.05]", 0.3), "small-obstacle");
  Trajectory line;
  line.state_size = 3;
  line.control_size = 2;
  for (int i = 0; i <= 10; ++i) line.rows.push_back({0.6 * i / 10.0, 0.6 * i, 0.0, 0.0, 10.0, 10.0});
  // Three copies of one start screen to one value, bit for bit, in one route class.
  std::vector<StartGuess> starts;
  for (const char* name : {"first", "copy_1", "copy_2"}) starts.push_back({name, 0.0, line});
  RefineSettings settings = p.refine;
  settings.processes = 1;
  settings.finalists = 1;
  const RefinementReport r = refine_candidates(p, starts, settings);
  REQUIRE(r.screen_intervals > 0);
  REQUIRE(r.winner == 0);
  CHECK(r.starts[1].screen.J == r.starts[0].screen.J);
  CHECK(r.starts[2].screen.J == r.starts[0].screen.J);
  // The first converged, reached the targets and cut the obstacle ...
  CHECK(r.starts[0].reached);
  CHECK_FALSE(r.starts[0].feasible);
  // ... and the copies, which could only converge to the same cut, were not solved again (they
  // were before: a finalist that broke the tolerance made room for the next-best start).
  CHECK_FALSE(r.starts[1].finalist);
  CHECK_FALSE(r.starts[2].finalist);
  CHECK(r.starts[1].nlp.status == NlpStatus::kNotRun);
}

TEST_CASE("data/three_robot_crossing.yaml: three robots cross without touching, near their bound", "[refine][data]") {
  Problem p = load_problem(test::source_path("data/three_robot_crossing.yaml"));
  p.optimizer.threads = 2;
  if (test::sanitized()) p.refine.search_generations = 16;  // the sanitizers run ~5× slower
  const Solution s = solve(p, Method::kDirect);  // the defaults, as a user who gives only the layout
  INFO(s.FullReport());
  REQUIRE(s.status == SolutionStatus::kLocallyOptimal);
  // No robot can be faster than alone in free space: r1 turns a quarter turn twice and drives 10.
  const double bound = (10.0 + std::numbers::pi) / 10.0;
  CHECK(s.evaluation.t_f >= bound - 1e-6);
  CHECK(s.evaluation.t_f <= 1.05 * bound);
  // Soft constraints trade clearance against time by the weights: here they cost almost nothing.
  CHECK(s.verification.p_phi + s.verification.p_chi < 1e-3);
  CHECK(s.verification.min_robot_distance >= p.group.min_distance() - 0.05);
}

// Pairs out of reach leave the Hessian's structure; what stays is the same number as with every
// pair, and what left was zero (the five-robot swap's first and last intervals have no pair near).
TEST_CASE("the Hessian keeps only the blocks of robot pairs within reach", "[refine]") {
  Problem p = circle_swap_problem(5);
  p.refine.transcription.intervals = 8;
  ShootingTranscription sparse(p, p.refine.transcription);
  const ShootingTranscription dense(p, p.refine.transcription);
  const Eigen::VectorXd z = active_point(dense, 5);
  sparse.couple_only_near(z, 0.5 * p.group.min_distance());
  REQUIRE(sparse.hessian_structure().size() < dense.hessian_structure().size());
  int free_intervals = 0;
  for (int k = 0; k < sparse.intervals(); ++k) free_intervals += sparse.coupled_pairs(k) == 0;
  CHECK(free_intervals > 0);
  CHECK(dense.coupled_pairs(0) == 10);
  Eigen::VectorXd lambda = Eigen::VectorXd::Random(dense.constraint_count());
  std::vector<double> hs, hd;
  sparse.hessian(z, 0.7, lambda.data(), hs);
  dense.hessian(z, 0.7, lambda.data(), hd);
  std::map<std::pair<int, int>, double> kept;
  for (std::size_t e = 0; e < hs.size(); ++e) kept[{sparse.hessian_structure()[e].row, sparse.hessian_structure()[e].col}] = hs[e];
  double dropped = 0.0, scale = 0.0;
  for (std::size_t e = 0; e < hd.size(); ++e) {
    const auto at = kept.find({dense.hessian_structure()[e].row, dense.hessian_structure()[e].col});
    scale = std::max(scale, std::abs(hd[e]));
    if (at == kept.end()) dropped = std::max(dropped, std::abs(hd[e]));
    else CHECK(at->second == hd[e]);
  }
  INFO("largest dropped entry " << dropped << " of " << scale);
  CHECK(dropped == 0.0);
}

TEST_CASE("one NLP solved twice in one process gives the same point, bit for bit", "[refine][determinism]") {
  // MUMPS's automatic ordering picks SCOTCH for a system of this size, and SCOTCH's random
  // generator carries its state from one ordering to the next: the three repeats of this solve
  // ended at three J's apart in the 11th digit, and a 16-robot run converged one start in 52–68
  // iterations from run to run. The solver's fixed ordering (AMF) carries no state.
  const Problem p = load_problem(test::source_path("data/sixteen_robot_field.yaml"));
  TranscriptionSettings ts = p.refine.transcription;
  ts.intervals = 80;
  const ShootingTranscription tr(p, ts);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(tr.variable_count());
  const Eigen::VectorXd x0 = p.group.initial_state(), xf = p.group.target_state();
  const int n = p.group.state_size(), N = tr.intervals();
  for (int k = 0; k <= N; ++k) z.segment(tr.state_index(k), n) = x0 + (xf - x0) * (static_cast<double>(k) / N);
  z[tr.time_index()] = 5.0;
  NlpOptions options;
  options.max_iterations = 3;
  const NlpSolution first = solve_transcription(tr, z, options);
  const NlpSolution second = solve_transcription(tr, z, options);
  REQUIRE(first.iterations == 3);
  REQUIRE(first.z.size() == tr.variable_count());
  CHECK(second.z == first.z);
  CHECK(second.J == first.J);
}
