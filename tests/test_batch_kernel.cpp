// The batch kernel (SIMD lanes, typed models) against the scalar RK4 path it replaces in the search:
// agreement per vector, independence of the batch, the exact trigonometry, the fallback.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include "ocp_group/evaluation/batch_kernel.hpp"
#include "ocp_group/search/evaluator_objective.hpp"
#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

// Sec. 7 of the paper (as tests/test_direct.cpp).
const std::vector<double> kPaperDirect = {
    15.0129, 17.4687, 17.6772, 2.2532,   12.5488,  9.0041,  0.3886,  19.9999, 19.3899, 19.01849, -8.8472,
    -15.2669, 10.5164, 19.9044, 16.5724, 18.0328,  17.5597, 18.3563, 16.8607, 8.2100,  -18.7127, 4.3724,
    -8.9377, -0.7936, 10.6309,  18.9660, 18.4597,  18.9742, 17.2781, 14.6362, 18.4152, -13.7367, -2.8521,
    17.0837, 18.1753, 17.5278,  9.4618,  19.5178,  17.6007, 11.3479, -0.6898, -5.4015, 19.9215,  9.6850,
    0.6628};

std::vector<SimdLevel> supported_levels() {
  std::vector<SimdLevel> out;
  for (SimdLevel l : {SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512})
    if (simd_level_supported(l)) out.push_back(l);
  return out;
}

std::vector<double> flat(const std::vector<std::vector<double>>& qs) {
  std::vector<double> out;
  for (const auto& q : qs) out.insert(out.end(), q.begin(), q.end());
  return out;
}

Problem rk4(Problem p, double stop_check_dt = 0.01) {
  p.integrator.kind = IntegratorKind::kRk4;
  p.integrator.rk4_dt = 0.01;
  p.integrator.stop_check_dt = stop_check_dt;
  return p;
}

// Points near `centre` (Gaussian, projected): trajectories that reach the targets and stop early.
std::vector<std::vector<double>> near(const SearchSpace& space, const Eigen::VectorXd& centre, double scale,
                                      int count) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, scale);
  std::vector<std::vector<double>> out(count, std::vector<double>(centre.data(), centre.data() + centre.size()));
  for (int i = 1; i < count; ++i) {
    for (double& v : out[i]) v += noise(rng);
    space.project(out[i].data());
  }
  return out;
}

// A good PMP vector of the paper's problem from a short search.
Eigen::VectorXd searched_pmp_vector(const Problem& p) {
  const auto ev = make_evaluator(p, Method::kPmp);
  const EvaluatorObjective objective(*ev);
  SomaOptions o;
  o.generations = 20;
  o.threads = 2;
  return ModifiedSoma(o).evolve(objective, ev->search_space()).best;
}

// Every vector's evaluation by the kernel agrees with the scalar path to `tol` (relative above 1).
void require_agreement(const Problem& p, Method method, const BatchKernelOptions& options, int count, double tol,
                       const std::vector<std::vector<double>>& extra = {}) {
  const auto ev = make_evaluator(p, method);
  const auto kernel = BatchKernel::make(*ev, p.integrator, options);
  REQUIRE(kernel);
  auto qs = test::random_points(ev->search_space(), count, 11);
  qs.insert(qs.end(), extra.begin(), extra.end());
  count = static_cast<int>(qs.size());
  const std::vector<double> batch = flat(qs);
  std::vector<Evaluation> fast(count);
  auto ws = kernel->make_workspace();
  kernel->evaluate(batch, fast, *ws);
  auto scratch = ev->make_scratch();
  int early = 0;
  double worst = 0.0;
  for (int i = 0; i < count; ++i) {
    const Evaluation e = ev->evaluate(qs[i], *scratch);
    const Evaluation& f = fast[i];
    INFO("vector " << i << ", status " << to_string(e.status) << " / " << to_string(f.status));
    REQUIRE(f.status == e.status);
    REQUIRE(f.stats.steps == e.stats.steps);
    for (auto [a, b] : {std::pair{f.t_f, e.t_f}, {f.sum_delta, e.sum_delta}, {f.p_phi, e.p_phi}, {f.p_chi, e.p_chi},
                        {f.objective, e.objective}}) {
      CAPTURE(a, b);
      const double relative = std::abs(a - b) / std::max(1.0, std::abs(b));
      worst = std::max(worst, relative);
      REQUIRE(relative <= tol);
    }
    early += e.status == EvaluationStatus::kEarlyStop;
  }
  WARN(to_string(method) << " on " << to_string(kernel->level()) << ": largest relative difference " << worst << ", "
                         << early << " of " << count << " stop early");
}

}  // namespace

TEST_CASE("the lane sincos is accurate to 1e-15 over the angles a search meets", "[batch]") {
  std::vector<double> x;
  for (int i = -20000; i <= 20000; ++i) x.push_back(i * 0.00731);  // |x| ≤ 146
  for (double v : {0.0, -0.0, 1e-300, 1e-8, M_PI / 4, M_PI / 2, M_PI, 1e4 + 0.3, -3e5})
    x.push_back(v);
  for (SimdLevel level : supported_levels()) {
    std::vector<double> s(x.size()), c(x.size());
    lane_sincos(level, x.data(), s.data(), c.data(), static_cast<int>(x.size()));
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      worst = std::max({worst, std::abs(s[i] - std::sin(x[i])), std::abs(c[i] - std::cos(x[i]))});
    INFO(to_string(level));
    REQUIRE(worst < 1e-15);
  }
}

TEST_CASE("PMP: the batch kernel agrees with the scalar RK4 path to 1e-12 per vector", "[batch]") {
  const Problem p = rk4(paper_problem());
  const auto space = make_evaluator(p, Method::kPmp)->search_space();
  const auto good = near(space, searched_pmp_vector(p), 0.01, 200);
  for (SimdLevel level : supported_levels())
    for (bool exact : {true, false}) {
      DYNAMIC_SECTION(to_string(level) << (exact ? " exact trig" : " sincos per stage")) {
        require_agreement(p, Method::kPmp, {exact, level}, test::sanitized() ? 40 : 300, 1e-12, good);
      }
    }
}

TEST_CASE("direct: the batch kernel agrees with the scalar RK4 path to 1e-12 per vector", "[batch]") {
  const Problem p = rk4(paper_problem());
  const auto space = make_evaluator(p, Method::kDirect)->search_space();
  const auto good = near(space, Eigen::Map<const Eigen::VectorXd>(kPaperDirect.data(), 45), 0.05, 200);
  for (SimdLevel level : supported_levels())
    for (bool exact : {true, false}) {
      DYNAMIC_SECTION(to_string(level) << (exact ? " angle addition" : " sincos per stage")) {
        require_agreement(p, Method::kDirect, {exact, level}, 200, 1e-12, good);
      }
    }
}

TEST_CASE("the kernel agrees for larger groups, the unicycle and a continuous early stop", "[batch]") {
  SECTION("8 differential-drive robots") {
    require_agreement(rk4(circle_swap_problem(8)), Method::kPmp, {}, 40, 1e-12);
    require_agreement(rk4(circle_swap_problem(8)), Method::kDirect, {}, 40, 1e-12);
  }
  SECTION("4 unicycles") {
    require_agreement(rk4(circle_swap_problem(4, "unicycle")), Method::kPmp, {}, 100, 1e-12);
    require_agreement(rk4(circle_swap_problem(4, "unicycle")), Method::kDirect, {}, 100, 1e-12);
  }
  SECTION("early stops, on the grid and continuous") {
    for (double grid : {0.01, 0.0}) {
      Problem p = rk4(paper_problem(), grid);
      p.cost.epsilon = 8.0;  // Σδ starts at 28: many trajectories reach this
      const auto space = make_evaluator(p, Method::kPmp)->search_space();
      require_agreement(p, Method::kPmp, {}, 100, 1e-12, near(space, searched_pmp_vector(p), 0.002, 200));
      p.cost.epsilon = 3.0;
      const auto dspace = make_evaluator(p, Method::kDirect)->search_space();
      require_agreement(p, Method::kDirect, {}, 100, 1e-12,
                        near(dspace, Eigen::Map<const Eigen::VectorXd>(kPaperDirect.data(), 45), 0.5, 200));
    }
  }
}

TEST_CASE("a vector's result does not depend on its batch or lane", "[batch]") {
  const Problem p = rk4(paper_problem());
  for (Method method : {Method::kPmp, Method::kDirect}) {
    const auto ev = make_evaluator(p, method);
    const int d = ev->dimension(), count = 37;
    const std::vector<double> batch = flat(test::random_points(ev->search_space(), count, 5));
    auto scratch = ev->make_scratch();
    std::vector<Evaluation> whole(count);
    ev->evaluate_batch(batch, whole, *scratch);
    for (int size : {1, 3, 8, 16}) {
      for (int begin = 0; begin < count; begin += size) {
        const int k = std::min(size, count - begin);
        std::vector<Evaluation> part(k);
        ev->evaluate_batch(std::span(batch).subspan(begin * d, k * d), part, *scratch);
        for (int i = 0; i < k; ++i) {
          REQUIRE(part[i].objective == whole[begin + i].objective);
          REQUIRE(part[i].t_f == whole[begin + i].t_f);
        }
      }
    }
  }
}

// The steps taken robot by robot when no collision term can be live leave out only exact zeros and
// must give the full step's bits (rounding included: see PmpLanes::robot_steps). Random vectors
// cross obstacles' reach and leave it again; vectors near an optimum stop early; larger groups mix
// robot-by-robot and full steps.
TEST_CASE("steps taken robot by robot are bit-identical to full steps", "[batch]") {
  auto same_bits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  auto check = [&](const Problem& p, const std::vector<std::vector<double>>& extra, int count) {
    const auto ev = make_evaluator(p, Method::kPmp);
    auto qs = test::random_points(ev->search_space(), count, 13);
    qs.insert(qs.end(), extra.begin(), extra.end());
    const std::vector<double> batch = flat(qs);
    for (SimdLevel level : supported_levels()) {
      BatchKernelOptions full, robot_by_robot;
      full.level = robot_by_robot.level = level;
      full.robot_steps = false;
      const auto a_kernel = BatchKernel::make(*ev, p.integrator, full);
      const auto b_kernel = BatchKernel::make(*ev, p.integrator, robot_by_robot);
      std::vector<Evaluation> a(qs.size()), b(qs.size());
      auto ws = a_kernel->make_workspace();
      a_kernel->evaluate(batch, a, *ws);
      b_kernel->evaluate(batch, b, *ws);
      int early = 0;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        INFO(p.source << " on " << to_string(level) << ", vector " << i);
        REQUIRE(a[i].status == b[i].status);
        REQUIRE(a[i].stats.steps == b[i].stats.steps);
        for (auto [x, y] : {std::pair{a[i].t_f, b[i].t_f}, {a[i].sum_delta, b[i].sum_delta}, {a[i].p_phi, b[i].p_phi},
                            {a[i].p_chi, b[i].p_chi}, {a[i].objective, b[i].objective}}) {
          CAPTURE(x, y);
          REQUIRE(same_bits(x, y));
        }
        early += a[i].status == EvaluationStatus::kEarlyStop;
      }
      if (!extra.empty()) REQUIRE(early > 0);
    }
  };
  check(rk4(paper_problem()), {}, test::sanitized() ? 200 : 2000);
  Problem stopping = rk4(paper_problem());
  stopping.cost.epsilon = 8.0;  // Σδ starts at 28: many trajectories reach this
  const auto space = make_evaluator(stopping, Method::kPmp)->search_space();
  check(stopping, near(space, searched_pmp_vector(stopping), 0.002, 200), 100);
  check(rk4(circle_swap_problem(2)), {}, 500);
  check(rk4(circle_swap_problem(4)), {}, 300);
  check(rk4(circle_swap_problem(4, "unicycle")), {}, 300);
  check(rk4(circle_swap_problem(8)), {}, 100);
}

TEST_CASE("exact trigonometry matches the sincos at every stage", "[batch]") {
  const Problem p = rk4(paper_problem());
  for (Method method : {Method::kPmp, Method::kDirect}) {
    const auto ev = make_evaluator(p, method);
    const auto exact = BatchKernel::make(*ev, p.integrator, {true, {}});
    const auto plain = BatchKernel::make(*ev, p.integrator, {false, {}});
    const int count = 200;
    const std::vector<double> batch = flat(test::random_points(ev->search_space(), count, 3));
    std::vector<Evaluation> a(count), b(count);
    auto wa = exact->make_workspace();
    auto wb = plain->make_workspace();
    exact->evaluate(batch, a, *wa);
    plain->evaluate(batch, b, *wb);
    for (int i = 0; i < count; ++i) {
      REQUIRE(a[i].status == b[i].status);
      REQUIRE(std::abs(a[i].objective - b[i].objective) <= 1e-12 * std::max(1.0, std::abs(b[i].objective)));
      REQUIRE(std::abs(a[i].t_f - b[i].t_f) <= 1e-12);
    }
  }
}

TEST_CASE("problems without a lane kernel take the scalar path", "[batch]") {
  Problem cvode = paper_problem();
  cvode.integrator.kind = IntegratorKind::kCvode;
  REQUIRE_FALSE(make_evaluator(cvode, Method::kPmp)->batch_kernel());
  Problem di = rk4(double_integrator_problem(-1.0, 0.0));
  const auto ev = make_evaluator(di, Method::kPmp);
  REQUIRE_FALSE(ev->batch_kernel());
  REQUIRE(make_evaluator(rk4(paper_problem()), Method::kPmp)->batch_kernel());
  const auto qs = test::random_points(ev->search_space(), 5, 1);
  std::vector<Evaluation> out(5);
  auto scratch = ev->make_scratch();
  ev->evaluate_batch(flat(qs), out, *scratch);
  for (int i = 0; i < 5; ++i) REQUIRE(out[i].objective == ev->evaluate(qs[i], *scratch).objective);
}

TEST_CASE("a vector outside the search box takes the scalar path inside a batch", "[batch]") {
  const Problem p = rk4(paper_problem());
  for (Method method : {Method::kPmp, Method::kDirect}) {
    const auto ev = make_evaluator(p, method);
    auto qs = test::random_points(ev->search_space(), 5, 2);
    const std::size_t shift = method == Method::kPmp ? p.group.state_size() : qs[0].size() - 1;
    qs[2][shift] = ev->search_space().upper[shift] + 0.5;  // t_lim beyond the kernel's step grid
    std::vector<Evaluation> out(5);
    auto scratch = ev->make_scratch();
    ev->evaluate_batch(flat(qs), out, *scratch);
    const Evaluation e = ev->evaluate(qs[2], *scratch);
    REQUIRE(out[2].objective == e.objective);
    REQUIRE(out[2].t_f == e.t_f);
    for (int i : {0, 1, 3, 4})
      REQUIRE(std::abs(out[i].objective - ev->evaluate(qs[i], *scratch).objective) <=
              1e-12 * std::max(1.0, std::abs(out[i].objective)));
  }
}
