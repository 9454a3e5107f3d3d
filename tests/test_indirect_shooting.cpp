// The smoothed penalty Hamiltonian and the indirect multiple-shooting solver: derivatives against
// central differences, the minimum-time double integrator's known extremal (SPEC §7), H_ε constancy,
// RK4 arcs against CVODE Adams, and two differential-drive robots with the collision penalty active.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "ocp_group/extremal/indirect_shooting.hpp"
#include "ocp_group/evaluation/integrator.hpp"
#include "ocp_group/models/model_registry.hpp"
#include "ocp_group/extremal/shooting_system.hpp"
#include "ocp_group/extremal/smoothed_hamiltonian.hpp"

using namespace ocp_group;

namespace {

std::shared_ptr<const RobotModel> model(const char* name) { return ModelRegistry::instance().find(name); }

// A double integrator from (−1, 0) to rest at the origin, the y axis at rest throughout: T* = 2.
Group double_integrator_group() {
  return Group({{"p", model("double_integrator"), Eigen::Vector4d(-1, 0, 0, 0), Eigen::Vector4d::Zero(),
                 Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)}},
               {}, 0.0);
}

// The exact extremal stretched to 2.2 s, with costates off in scale and slope.
ExtremalGuess perturbed_double_integrator_guess() {
  ExtremalGuess g;
  g.final_time = 2.2;
  for (int i = 0; i <= 100; ++i) {
    const double t = g.final_time * i / 100, s = t / 1.1;
    g.times.push_back(t);
    g.states.push_back(Eigen::Vector4d(s <= 1 ? -1 + s * s / 2 : -(2 - s) * (2 - s) / 2, 0, s <= 1 ? s : 2 - s, 0));
    g.costates.push_back(Eigen::Vector4d(1.2, 0, 1.1 - 0.9 * s, 0));
  }
  return g;
}

// Two differential-drive robots driving side by side 1 apart, 4 along x, with d = 1.5: straight at
// full speed they violate χ all the way, so the optimum bows them apart.
Group side_by_side_group() {
  const auto dd = model("differential_drive");
  const Eigen::Vector2d lo(-10, -10), hi(10, 10);
  return Group({{"a", dd, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 0, 0), lo, hi},
                {"b", dd, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(4, 1, 0), lo, hi}},
               {}, 1.5);
}
constexpr double kSideBySideB = 2.0;

// Straight lines at full speed; ψ_x shares H = 0 between the robots.
ExtremalGuess straight_line_guess() {
  ExtremalGuess g;
  g.final_time = 0.4;
  const double penalty = kSideBySideB * std::pow(1.5 * 1.5 - 1.0, 2);
  for (int i = 0; i <= 40; ++i) {
    const double t = g.final_time * i / 40;
    Eigen::VectorXd x(6), psi(6);
    x << 10 * t, 0, 0, 10 * t, 1, 0;
    psi << (1 + penalty) / 20, 0, 0, (1 + penalty) / 20, 0, 0;
    g.times.push_back(t);
    g.states.push_back(x);
    g.costates.push_back(psi);
  }
  return g;
}

// The smoothed flow as an ODE for CVODE, in physical time.
class SmoothedFlow final : public HybridSystem {
 public:
  explicit SmoothedFlow(const SmoothedHamiltonian& h) : h_(h) {}
  int size() const override { return 2 * h_.state_size(); }
  void rhs(double, const double* z, double* dz) override { h_.flow(z, dz); }
  void set_modes_from_state(double, const double*) override {}
  int switch_root_count() const override { return 0; }
  void switch_roots(double, const double*, double*) override {}
  void on_switch(double, const double*, const int*) override {}
  double stop_function(const double*) const override { return 1.0; }
  std::span<const double> breakpoints() const override { return {}; }
  void record(double, const double*, std::vector<double>&) override {}

 private:
  const SmoothedHamiltonian& h_;
};

// Largest difference between the RK4 arcs of a converged result and CVODE Adams at rtol 1e-10 from
// the same node values.
double rk4_against_cvode(const Group& group, double a, double b, const IndirectShootingSettings& s,
                         const IndirectShootingResult& r) {
  const SmoothedHamiltonian h(group, a, b, s.epsilon);
  const MultipleShooting shooting(h, s.intervals, s.substeps);
  SmoothedFlow flow(h);
  IntegratorSettings tight;
  tight.rtol = 1e-10;
  tight.atol = 1e-12;
  tight.max_steps = 1000000;
  tight.stop_check_dt = 0.0;
  CvodeWorkspace cvode(flow.size(), 0, tight);
  double worst = 0.0;
  for (int k = 0; k < s.intervals; ++k) {
    Eigen::VectorXd z(2 * group.state_size());
    z << r.node_states[k], r.node_costates[k];
    std::vector<double> y(z.data(), z.data() + z.size());
    const IntegrationOutcome out = cvode.integrate(flow, y, r.final_time / s.intervals, nullptr);
    REQUIRE(out.status == EvaluationStatus::kTimeLimit);
    shooting.integrate_arc(z, r.final_time, nullptr);
    for (int i = 0; i < z.size(); ++i) worst = std::max(worst, std::abs(z[i] - y[i]));
  }
  return worst;
}

}  // namespace

TEST_CASE("indirect shooting settings validate their fields", "[shooting]") {
  IndirectShootingSettings s;
  std::string why;
  REQUIRE(s.IsValid(&why));
  s.epsilon = 0.0;
  REQUIRE_FALSE(s.IsValid(&why));
  REQUIRE(why.find("epsilon") != std::string::npos);
  s = {};
  s.intervals = 0;
  REQUIRE_FALSE(s.IsValid(&why));
  s = {};
  s.substeps = 0;
  REQUIRE_FALSE(s.IsValid(&why));
  s = {};
  s.tolerance = -1.0;
  REQUIRE_FALSE(s.IsValid(&why));
}

TEST_CASE("the smoothed Hamiltonian's flow is its symplectic gradient and its Jacobian matches differences",
          "[shooting]") {
  // A mixed group with an obstacle and both penalties active at the test points.
  const auto dd = model("differential_drive"), di = model("double_integrator");
  const Group g({{"a", dd, Eigen::Vector3d(4.5, 7.2, 0.3), Eigen::Vector3d::Zero(), Eigen::Vector2d(-10, -10),
                  Eigen::Vector2d(10, 10)},
                 {"b", di, Eigen::Vector4d(5.5, 7.0, 0.1, -0.2), Eigen::Vector4d::Zero(), Eigen::Vector2d(-1, -2),
                  Eigen::Vector2d(1, 3)}},
                {{5.0, 8.0, 2.0}}, 2.0);
  const SmoothedHamiltonian h(g, 2.0, 3.0, 0.3);
  const int d = 2 * g.state_size();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd z(d);
    z << 4.5, 7.2, 0.3, 5.5, 7.0, 0.1, -0.2, 0.2, -0.1, 0.05, 0.3, -0.2, 0.1, 0.25;
    for (int i = 0; i < d; ++i) z[i] += jitter(rng);
    double obstacle = 0.0, collision = 0.0;
    h.penalty_integrands(z.data(), &obstacle, &collision);
    REQUIRE(obstacle > 0.0);
    REQUIRE(collision > 0.0);
    Eigen::VectorXd dz(d), grad(d), dz2(d);
    Eigen::MatrixXd jac;
    h.flow(z.data(), dz.data());
    h.gradient(z.data(), grad.data());
    h.flow_jacobian(z.data(), dz2.data(), jac);
    REQUIRE((dz - dz2).norm() < 1e-13);
    const double step = 1e-6;
    for (int k = 0; k < d; ++k) {
      Eigen::VectorXd zp = z, zm = z, fp(d), fm(d);
      zp[k] += step;
      zm[k] -= step;
      // Central differences: O(step²) truncation, O(1e-16/step) rounding.
      REQUIRE(grad[k] == Approx((h.value(zp.data()) - h.value(zm.data())) / (2 * step)).margin(1e-7));
      h.flow(zp.data(), fp.data());
      h.flow(zm.data(), fm.data());
      const Eigen::VectorXd column = (fp - fm) / (2 * step);
      for (int r = 0; r < d; ++r) REQUIRE(jac(r, k) == Approx(column[r]).margin(1e-6));
    }
    // ẋ = ∂H_ε/∂ψ and ψ̇ = −∂H_ε/∂x.
    const int n = g.state_size();
    REQUIRE((dz.head(n) - grad.tail(n)).norm() < 1e-13);
    REQUIRE((dz.tail(n) + grad.head(n)).norm() < 1e-13);
  }
}

TEST_CASE("the shooting residual's Jacobian matches central differences", "[shooting]") {
  const Group g = side_by_side_group();
  const SmoothedHamiltonian h(g, 2.0, kSideBySideB, 0.05);
  const MultipleShooting shooting(h, 3, 10);
  const ExtremalGuess guess = straight_line_guess();
  std::vector<Eigen::VectorXd> nodes;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd z(12);
    z << guess.states[k * 40 / 3], guess.costates[k * 40 / 3];
    for (int i = 0; i < 12; ++i) z[i] += jitter(rng);  // so that σ is away from saturation
    nodes.push_back(z);
  }
  const Eigen::VectorXd w = shooting.pack(nodes, 0.42);
  REQUIRE(w.size() == 6 + 12 * 2 + 1);
  Eigen::VectorXd r, r2;
  Eigen::SparseMatrix<double> jac;
  shooting.residual_jacobian(w, r, jac);
  shooting.residual(w, r2);
  REQUIRE((r - r2).norm() < 1e-14);
  const Eigen::MatrixXd dense(jac);
  const double step = 1e-6;
  for (int k = 0; k < w.size(); ++k) {
    Eigen::VectorXd wp = w, wm = w, rp, rm;
    wp[k] += step;
    wm[k] -= step;
    shooting.residual(wp, rp);
    shooting.residual(wm, rm);
    const Eigen::VectorXd column = (rp - rm) / (2 * step);
    for (int i = 0; i < w.size(); ++i) REQUIRE(dense(i, k) == Approx(column[i]).margin(1e-6));
  }
}

TEST_CASE("indirect shooting finds the minimum-time double integrator's extremal", "[shooting]") {
  const Group g = double_integrator_group();
  for (double eps : {1e-2, 1e-3}) {
    DYNAMIC_SECTION("epsilon " << eps) {
      IndirectShootingSettings s;
      s.epsilon = eps;
      s.intervals = 20;
      s.substeps = 200;
      const IndirectShootingResult r = solve_indirect_shooting(g, 0.0, 0.0, perturbed_double_integrator_guess(), s);
      INFO(r.message);
      REQUIRE(r.converged);
      REQUIRE(r.iterations <= 8);
      REQUIRE(r.residual_norm <= s.tolerance);
      REQUIRE(r.initial_residual_norm > 0.1);  // the guess is 10 % off in t_f
      // The smoothed control loses time only near the switch and the two ends, where |σ| < O(ε):
      // T_ε − T* is measured ≈ 0.82ε² (7.2e-3, 8.1e-5, 8.2e-7 at ε = 1e-1, 1e-2, 1e-3), and the
      // smoothed control is admissible, so T_ε ≥ T*.
      REQUIRE(r.final_time >= 2.0 - 1e-12);
      REQUIRE(r.final_time - 2.0 <= eps * eps);
      REQUIRE(r.objective == Approx(r.final_time).epsilon(1e-15));
      // Costate (1, 1 − t) up to scale (the scale is 1 + O(ε): H_ε = 0 fixes it).
      const double scale = r.node_costates[0][0];
      REQUIRE(scale == Approx(1.0).margin(2 * eps));
      for (const ExtremalSample& e : r.trajectory) {
        REQUIRE(e.psi[0] == Approx(scale).margin(1e-9));
        REQUIRE(e.psi[2] / scale == Approx(1.0 - e.t).margin(2 * eps));
        REQUIRE(std::abs(e.psi[1]) + std::abs(e.psi[3]) < 1e-9);  // the y axis stays at rest
        if (std::abs(e.t - 1.0) > 10 * eps) REQUIRE(std::abs(e.u[0]) > 0.99);
        if (e.t < 1.0 - 10 * eps) REQUIRE(e.u[0] > 0.0);
        if (e.t > 1.0 + 10 * eps) REQUIRE(e.u[0] < 0.0);
      }
      REQUIRE((r.node_states.back() - g.target_state()).norm() < 1e-10);
      REQUIRE(r.sign_violations == 0);
      // (c) H_ε is constant along the extremal and zero at free t_f.
      REQUIRE(r.hamiltonian_drift <= 1e-6);
      REQUIRE(std::abs(r.trajectory.back().hamiltonian) <= 1e-10);
      // The fixed-step arcs are converged: CVODE Adams at rtol 1e-10 gives the same arcs.
      REQUIRE(rk4_against_cvode(g, 0.0, 0.0, s, r) <= 1e-7);
    }
  }
}

TEST_CASE("single shooting (M = 1) and multiple shooting find the same extremal", "[shooting]") {
  const Group g = double_integrator_group();
  IndirectShootingSettings s;
  s.epsilon = 1e-2;
  s.intervals = 1;
  s.substeps = 2000;
  const IndirectShootingResult single = solve_indirect_shooting(g, 0.0, 0.0, perturbed_double_integrator_guess(), s);
  s.intervals = 20;
  s.substeps = 100;
  const IndirectShootingResult multiple = solve_indirect_shooting(g, 0.0, 0.0, perturbed_double_integrator_guess(), s);
  REQUIRE(single.converged);
  REQUIRE(multiple.converged);
  REQUIRE(single.node_states.size() == 2);
  REQUIRE(single.final_time == Approx(multiple.final_time).margin(1e-12));  // same RK4 step: same discrete map
  REQUIRE((single.node_costates[0] - multiple.node_costates[0]).norm() < 1e-10);
}

TEST_CASE("two differential-drive robots with the collision penalty active converge to a smoothed extremal",
          "[shooting]") {
  const Group g = side_by_side_group();
  IndirectShootingSettings s;
  s.intervals = 20;
  s.substeps = 50;
  // At ε = 1e-3 the straight line saturates tanh and the Jacobian is singular; ε = 1e-2 starts it.
  s.epsilon = 1e-2;
  const IndirectShootingResult coarse = solve_indirect_shooting(g, 2.0, kSideBySideB, straight_line_guess(), s);
  INFO(coarse.message);
  REQUIRE(coarse.converged);
  REQUIRE(coarse.iterations <= 15);
  s.epsilon = 1e-3;
  s.substeps = 400;
  const IndirectShootingResult r = solve_indirect_shooting(g, 2.0, kSideBySideB, guess_from(coarse), s);
  INFO(r.message);
  REQUIRE(r.converged);
  REQUIRE(r.iterations <= 15);
  REQUIRE(r.residual_norm <= s.tolerance);
  REQUIRE((r.node_states.back() - g.target_state()).norm() < 1e-10);
  // The penalty is active and the robots bow apart, mirror images about y = 1/2.
  REQUIRE(r.collision_penalty > 0.1);
  double widest = 0.0;
  for (const ExtremalSample& e : r.trajectory) {
    REQUIRE(e.x[3] == Approx(e.x[0]).margin(1e-8));
    REQUIRE(e.x[4] == Approx(1.0 - e.x[1]).margin(1e-8));
    widest = std::max(widest, e.x[4] - e.x[1]);
  }
  REQUIRE(widest > 1.2);
  // Cheaper than the straight line, J = 0.4 + 0.4·b·(d² − 1)².
  REQUIRE(r.objective < 0.4 + 0.4 * kSideBySideB * std::pow(1.5 * 1.5 - 1.0, 2));
  REQUIRE(r.objective == Approx(r.final_time + r.collision_penalty).epsilon(1e-14));
  REQUIRE(r.obstacle_penalty == 0.0);
  // Bang and singular stretches both occur (one wheel at its bound while the other turns the robot).
  REQUIRE(r.singular_fraction > 0.1);
  REQUIRE(r.singular_fraction < 0.9);
  REQUIRE(r.sign_violations == 0);
  REQUIRE(r.hamiltonian_drift <= 1e-6);
  // RK4 converges only at second order where a penalty switches on (μ² is C¹), hence 400 substeps.
  REQUIRE(rk4_against_cvode(g, 2.0, kSideBySideB, s, r) <= 1e-7);
  // Less smoothing costs less: J = 0.896746 at ε = 1e-2, 0.894082 at ε = 1e-3.
  REQUIRE(r.objective < coarse.objective);
  REQUIRE(coarse.objective - r.objective < 1e-2);
}
