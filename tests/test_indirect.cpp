// The indirect evaluator: known optimal answers, Hamiltonian constancy, CVODE against RK4,
// failures as penalties, and thread safety.
#include <catch2/catch.hpp>

#include <thread>

#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/evaluation/indirect_evaluator.hpp"
#include "ocp_group/models/model_registry.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

// ψ(0) ∝ (1, 0, 1, 0) for (x, y, vx, vy): p(t) = (1, 1 − t) up to scale on the x axis (SPEC §7).
std::vector<double> double_integrator_optimum() {
  const double s = 1.0 / std::sqrt(2.0);
  return {s, 0.0, s, 0.0, /*q_T*/ 0.0, /*special ax*/ 0.0, /*special ay*/ 0.0};
}

Problem tight_double_integrator(IntegratorKind kind) {
  Problem p = double_integrator_problem(-1.0, 0.0);
  p.cost.epsilon = 1e-4;
  p.cost.epsilon0 = 1e-9;
  p.integrator.kind = kind;
  p.integrator.rtol = 1e-10;
  p.integrator.atol = 1e-12;
  p.integrator.max_step = 0.01;
  p.integrator.rk4_dt = 1e-4;
  p.integrator.stop_check_dt = 0.0;  // continuous early stop: t_f is the crossing itself
  return p;
}

double hamiltonian_drift(const IndirectEvaluator& ev, const Trajectory& tr) {
  const int n = tr.state_size, m = tr.control_size;
  double lo = 1e300, hi = -1e300;
  for (const auto& row : tr.rows) {
    const double h = ev.hamiltonian().value(row.data() + 1, row.data() + 1 + n + m, row.data() + 1 + n);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  return hi - lo;
}

}  // namespace

TEST_CASE("minimum-time double integrator: the known costate reaches the origin at T = 2", "[indirect]") {
  for (IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kRk4}) {
    DYNAMIC_SECTION(to_string(kind)) {
      const Problem p = tight_double_integrator(kind);
      const IndirectEvaluator ev(p);
      auto scratch = ev.make_scratch();
      Trajectory tr;
      const auto q = double_integrator_optimum();
      const Evaluation e = ev.evaluate(q, *scratch, &tr);
      REQUIRE(e.status == EvaluationStatus::kEarlyStop);
      REQUIRE(e.t_f == Approx(2.0).margin(1e-3));
      REQUIRE(e.sum_delta < 1e-4 + 1e-12);
      REQUIRE(e.p_phi == 0.0);
      REQUIRE(e.J == Approx(e.t_f + e.F));
      // One switch, at t = 1, from +1 to −1.
      for (const auto& row : tr.rows) {
        const double t = row[0], ax = row[1 + 4];
        if (t < 0.99) REQUIRE(ax == 1.0);
        if (t > 1.01) REQUIRE(ax == -1.0);
      }
      // Into the special-mode band at σ = +ε₀ and out of it at σ = −ε₀.
      if (kind == IntegratorKind::kCvode) REQUIRE(e.stats.events == 2);
    }
  }
}

TEST_CASE("H stays constant along an extremal without active penalties", "[indirect]") {
  SECTION("double integrator") {
    const Problem p = tight_double_integrator(IntegratorKind::kCvode);
    const IndirectEvaluator ev(p);
    auto scratch = ev.make_scratch();
    Trajectory tr;
    ev.evaluate(double_integrator_optimum(), *scratch, &tr);
    REQUIRE(tr.rows.size() > 100);
    REQUIRE(hamiltonian_drift(ev, tr) < 1e-6);
  }
  SECTION("two differential-drive robots far from obstacles and from each other") {
    Problem p = paper_problem();
    p.group = Group(p.group.robots(), {}, 0.5);  // no obstacles; the robots never come within 0.5
    p.cost.epsilon0 = 1e-9;
    p.integrator.kind = IntegratorKind::kCvode;
    p.integrator.rtol = 1e-10;
    p.integrator.atol = 1e-12;
    p.integrator.max_step = 0.01;
    p.integrator.max_steps = 200000;
    p.integrator.max_events = 10000;
    const IndirectEvaluator ev(p);
    auto scratch = ev.make_scratch();
    Trajectory tr;
    const std::vector<double> q = {0.7722, 0.2142, -0.2825, -0.2968, -0.23, 0.3702, -1.5112, 0.0179, 3.3965, -2.96, -0.5945};
    const Evaluation e = ev.evaluate(q, *scratch, &tr);
    REQUIRE_FALSE(is_failure(e.status));
    REQUIRE(e.p_chi == 0.0);
    REQUIRE(e.stats.events >= 1);  // the extremal does switch
    REQUIRE(hamiltonian_drift(ev, tr) < 1e-6);
  }
}

TEST_CASE("CVODE and RK4 with a small step agree on the paper's problem", "[indirect]") {
  Problem cv = paper_problem();
  cv.integrator.kind = IntegratorKind::kCvode;
  cv.integrator.rtol = 1e-9;
  cv.integrator.atol = 1e-11;
  cv.integrator.max_step = 0.01;
  cv.integrator.max_steps = 100000;
  cv.integrator.max_events = 100000;
  const IndirectEvaluator ev_cv(cv);
  auto s_cv = ev_cv.make_scratch();
  // RK4 holds the control chosen at the start of each step, so every switch time is quantised to the
  // step: agreement is to round-off where the extremal does not switch, and of first order in dt where
  // it does (CVODE places each switch by root finding).
  std::vector<double> coarse, fine;
  int smooth = 0;
  for (double dt : {1e-4, 1e-5}) {
    Problem rk = cv;
    rk.integrator.kind = IntegratorKind::kRk4;
    rk.integrator.rk4_dt = dt;
    const IndirectEvaluator ev_rk(rk);
    auto s_rk = ev_rk.make_scratch();
    for (const auto& q : test::random_points(ev_cv.search_space(), 12, 99)) {
      Trajectory tcv, trk;
      const Evaluation a = ev_cv.evaluate(q, *s_cv, &tcv);
      const Evaluation b = ev_rk.evaluate(q, *s_rk, &trk);
      REQUIRE_FALSE(is_failure(a.status));
      REQUIRE(a.status == b.status);
      REQUIRE(a.t_f == Approx(b.t_f).margin(1e-9));
      if (a.p_phi + a.p_chi > 0.0) continue;  // deep penetrations are chaotic: not a fair comparison
      double diff = 0.0;
      for (int i = 1; i <= 6; ++i) diff = std::max(diff, std::abs(tcv.rows.back()[i] - trk.rows.back()[i]));
      if (a.stats.events == 0) {
        REQUIRE(diff < 1e-8);
        smooth += dt == 1e-5;
      } else {
        (dt == 1e-4 ? coarse : fine).push_back(diff);
      }
    }
  }
  REQUIRE(smooth >= 1);
  REQUIRE(fine.size() >= 8);
  std::sort(coarse.begin(), coarse.end());
  std::sort(fine.begin(), fine.end());
  const double median_coarse = coarse[coarse.size() / 2], median_fine = fine[fine.size() / 2];
  INFO("median terminal-state difference: dt=1e-4 " << median_coarse << ", dt=1e-5 " << median_fine);
  REQUIRE(median_fine < 0.05);                 // 0.5 % of the 14 m travelled
  REQUIRE(median_coarse / median_fine > 5.0);  // first-order convergence (ideally 10)
}

TEST_CASE("an integration failure is a counted penalty never an exception", "[indirect]") {
  Problem p = paper_problem();
  p.integrator.kind = IntegratorKind::kCvode;  // CVODE's step and event budgets are what fail here
  SECTION("too many events") {
    p.integrator.max_events = 0;
    const IndirectEvaluator ev(p);
    auto s = ev.make_scratch();
    int failures = 0;
    for (const auto& q : test::random_points(ev.search_space(), 20, 4)) {
      const Evaluation e = ev.evaluate(q, *s);
      if (is_failure(e.status)) {
        ++failures;
        REQUIRE(e.status == EvaluationStatus::kTooManyEvents);
        REQUIRE(e.objective == kFailureValue);
      }
    }
    REQUIRE(failures > 0);
  }
  SECTION("too much work") {
    p.integrator.max_steps = 5;
    const IndirectEvaluator ev(p);
    auto s = ev.make_scratch();
    const Evaluation e = ev.evaluate(test::random_points(ev.search_space(), 1, 4)[0], *s);
    REQUIRE(e.status == EvaluationStatus::kTooMuchWork);
    REQUIRE(e.objective == kFailureValue);
  }
}

namespace {
struct Exploder {  // ẋ = 1/(1 − x): blows up at x = 1, to provoke non-finite states
  static constexpr const char* kName = "test_exploder";
  static constexpr int kStateSize = 2, kControlSize = 1, kPositionX = 0, kPositionY = 1;
  static constexpr bool kControlAffine = true;
  static constexpr double kSwitchingGain = 1.0;
  static std::vector<std::string> state_names() { return {"x", "y"}; }
  static std::vector<std::string> control_names() { return {"u"}; }
  template <class S>
  static void dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u, Eigen::Matrix<S, 2, 1>& dx) {
    using std::sqrt;
    dx[0] = S(1.0) + 0.0 * u[0];
    dx[1] = sqrt(S(1.0) - x[0]);  // NaN once x passes 1
  }
};
}  // namespace

TEST_CASE("a non-finite state ends the evaluation with a status", "[indirect]") {
  // Built directly, not registered: the registry is global, and tests that iterate over it (every
  // registered model must be well behaved) would meet this one in whatever order the cases run.
  const std::shared_ptr<const RobotModel> model = std::make_shared<const ModelAdapter<Exploder>>();
  for (IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kRk4}) {
    Problem p;
    p.group = Group({{"e", model, Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 5), Eigen::VectorXd::Constant(1, -1),
                      Eigen::VectorXd::Constant(1, 1)}},
                    {}, 0.0);
    p.integrator.kind = kind;
    const IndirectEvaluator ev(p);
    auto s = ev.make_scratch();
    const std::vector<double> q = {0.6, 0.8, 0.0, 0.0};
    const Evaluation e = ev.evaluate(q, *s);
    REQUIRE(e.status == EvaluationStatus::kNonFinite);
    REQUIRE(e.objective == kFailureValue);
  }
}

TEST_CASE("one evaluator shared by threads gives the serial results", "[indirect][threads]") {
  const Problem p = paper_problem();
  const IndirectEvaluator ev(p);
  const auto points = test::random_points(ev.search_space(), 64, 21);
  std::vector<double> serial(points.size()), parallel(points.size());
  {
    auto s = ev.make_scratch();
    for (std::size_t i = 0; i < points.size(); ++i) serial[i] = ev.evaluate(points[i], *s).objective;
  }
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      auto s = ev.make_scratch();
      for (std::size_t i = t; i < points.size(); i += 4) parallel[i] = ev.evaluate(points[i], *s).objective;
    });
  for (auto& th : threads) th.join();
  REQUIRE(serial == parallel);
}

TEST_CASE("the indirect search vector has the layout of SPEC §3", "[indirect]") {
  const Problem p = paper_problem();
  const IndirectEvaluator ev(p);
  const SearchSpace& s = ev.search_space();
  REQUIRE(s.dimension() == 11);
  REQUIRE(s.sphere_begin == 0);
  REQUIRE(s.sphere_size == 6);
  REQUIRE(s.lower[6] == -2.0);
  REQUIRE(s.upper[6] == 1.0);
  for (int i = 7; i < 11; ++i) {
    REQUIRE(s.lower[i] == -10.0);
    REQUIRE(s.upper[i] == 10.0);
  }
  REQUIRE(ev.parameter_names().size() == 11);
  // The time limit is t⁺ + q_T.
  auto scratch = ev.make_scratch();
  std::vector<double> q(11, 0.0);
  q[0] = 1.0;
  q[6] = -2.0;
  const Evaluation e = ev.evaluate(q, *scratch);
  REQUIRE(e.status == EvaluationStatus::kTimeLimit);
  REQUIRE(e.t_f == Approx(1.5));
}
