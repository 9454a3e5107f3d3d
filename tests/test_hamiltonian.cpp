// The penalty Hamiltonian: ψ̇ = −∂H/∂x and σ = g·∂H/∂u against finite differences of H, with the
// penalties active (robots inside obstacles and closer than d).
#include <catch2/catch.hpp>

#include <random>

#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/models/model_registry.hpp"
#include "ocp_group/evaluation/penalty_hamiltonian.hpp"

using namespace ocp_group;

namespace {

// Three robots of mixed models, placed so that each is inside an obstacle and all pairs are too close.
Group crowded_group() {
  auto dd = ModelRegistry::instance().find("differential_drive");
  auto uni = ModelRegistry::instance().find("unicycle");
  auto di = ModelRegistry::instance().find("double_integrator");
  const Eigen::Vector2d lo(-10, -10), hi(10, 10);
  return Group({{"a", dd, Eigen::Vector3d(4.5, 7.2, 0.3), Eigen::Vector3d::Zero(), lo, hi},
                {"b", uni, Eigen::Vector3d(5.3, 6.5, -1.1), Eigen::Vector3d::Zero(), lo, hi},
                {"c", di, Eigen::Vector4d(4.9, 6.1, 0.4, -0.2), Eigen::Vector4d::Zero(), lo, hi}},
               {{5.0, 8.0, 2.0}, {5.0, 5.5, 1.5}}, 2.0);
}

}  // namespace

TEST_CASE("the crowded group really has every penalty active", "[hamiltonian]") {
  const Group g = crowded_group();
  const Eigen::VectorXd x = g.initial_state();
  REQUIRE(g.obstacle_penalty(x.data()) > 0.1);
  REQUIRE(g.collision_penalty(x.data()) > 0.1);
  for (int j = 0; j < g.robot_count(); ++j) {
    REQUIRE(g.obstacle_clearance(x.data(), j) < 0.0);
    REQUIRE(g.nearest_robot_distance(x.data(), j) < 2.0);
  }
}

TEST_CASE("costate right-hand side equals −∂H/∂x by central differences", "[hamiltonian]") {
  const Group g = crowded_group();
  const PenaltyHamiltonian h(g, 2.0, 3.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = g.state_size(), m = g.control_size();
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x = g.initial_state(), psi(n), ctrl(m);
    for (int i = 0; i < n; ++i) {
      x[i] += 0.1 * u(rng);
      psi[i] = u(rng);
    }
    for (int i = 0; i < m; ++i) ctrl[i] = 10.0 * u(rng);
    Eigen::VectorXd dx(n), dpsi(n), dx_ad(n), dpsi_ad(n);
    h.state_costate(x.data(), psi.data(), ctrl.data(), dx.data(), dpsi.data());
    h.state_costate_autodiff(x.data(), psi.data(), ctrl.data(), dx_ad.data(), dpsi_ad.data());
    const double step = 1e-6;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += step;
      xm[k] -= step;
      const double fd = -(h.value(xp.data(), psi.data(), ctrl.data()) - h.value(xm.data(), psi.data(), ctrl.data())) / (2 * step);
      // μ² is C¹ with a kink in its second derivative, so central differences stay O(h) accurate at worst.
      REQUIRE(dpsi[k] == Approx(fd).margin(1e-5));
      REQUIRE(dpsi_ad[k] == Approx(dpsi[k]).margin(1e-12));
    }
    // ∂H/∂ψ = f: the state equation.
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd pp = psi, pm = psi;
      pp[k] += step;
      pm[k] -= step;
      const double fd = (h.value(x.data(), pp.data(), ctrl.data()) - h.value(x.data(), pm.data(), ctrl.data())) / (2 * step);
      REQUIRE(dx[k] == Approx(fd).margin(1e-6));
    }
  }
}

TEST_CASE("switching functions equal the model's gain times ∂H/∂u", "[hamiltonian]") {
  const Group g = crowded_group();
  const PenaltyHamiltonian h(g, 2.0, 2.0);
  const int n = g.state_size(), m = g.control_size();
  Eigen::VectorXd x = g.initial_state(), psi = Eigen::VectorXd::LinSpaced(n, -0.9, 0.8), ctrl = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd sigma(m);
  h.switching(x.data(), psi.data(), sigma.data());
  const double gains[] = {2.0, 2.0, 1.0, 1.0, 1.0, 1.0};  // differential drive (45)-(46) uses 2·∂H/∂u
  for (int k = 0; k < m; ++k) {
    Eigen::VectorXd up = ctrl, um = ctrl;
    up[k] += 1e-5;
    um[k] -= 1e-5;
    const double fd = (h.value(x.data(), psi.data(), up.data()) - h.value(x.data(), psi.data(), um.data())) / 2e-5;
    REQUIRE(sigma[k] == Approx(gains[k] * fd).margin(1e-8));
  }
}

TEST_CASE("the control law picks bang values outside the band and the special value inside", "[hamiltonian]") {
  REQUIRE(control_mode(0.5, 0.1) == 1);
  REQUIRE(control_mode(-0.5, 0.1) == -1);
  REQUIRE(control_mode(0.05, 0.1) == 0);
  REQUIRE(control_mode(-0.0999, 0.1) == 0);
}

TEST_CASE("the paper's costate equations (corrected (44)) for two differential-drive robots", "[hamiltonian]") {
  const Problem p = paper_problem();
  const PenaltyHamiltonian h(p.group, 2.0, 2.0);
  // Robot 1 inside the upper obstacle, robot 2 within d of robot 1.
  const double x[6] = {5.5, 7.0, 0.4, 6.0, 8.2, -0.3};
  const double psi[6] = {0.1, 0.2, -0.3, 0.4, -0.5, 0.6};
  const double u[4] = {10, -10, 3, 10};
  double dx[6], dpsi[6];
  h.state_costate(x, psi, u, dx, dpsi);
  auto mu = [](double a) { return a > 0 ? a : 0.0; };
  for (int j = 0; j < 2; ++j) {
    const double xj = x[3 * j], yj = x[3 * j + 1], xk = x[3 * (1 - j)], yk = x[3 * (1 - j) + 1];
    double ex = 0, ey = 0;
    for (auto [ox, oy] : {std::pair{5.0, 8.0}, std::pair{5.0, 2.0}}) {
      const double phi = 4.0 - (ox - xj) * (ox - xj) - (oy - yj) * (oy - yj);
      ex += 4 * 2.0 * mu(phi) * (ox - xj);
      ey += 4 * 2.0 * mu(phi) * (oy - yj);
    }
    const double chi = 4.0 - (xj - xk) * (xj - xk) - (yj - yk) * (yj - yk);
    ex -= 4 * 2.0 * mu(chi) * (xj - xk);
    ey -= 4 * 2.0 * mu(chi) * (yj - yk);
    const double v = 0.5 * (u[2 * j] + u[2 * j + 1]), th = x[3 * j + 2];
    REQUIRE(dpsi[3 * j] == Approx(ex).margin(1e-12));
    REQUIRE(dpsi[3 * j + 1] == Approx(ey).margin(1e-12));
    REQUIRE(dpsi[3 * j + 2] == Approx(v * (psi[3 * j] * std::sin(th) - psi[3 * j + 1] * std::cos(th))).margin(1e-12));
  }
}
