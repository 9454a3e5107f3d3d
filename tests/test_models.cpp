// Robot models: automatic-differentiation Jacobians against central finite differences, closed
// forms against automatic differentiation, and the layout of groups of several robots.
#include <catch2/catch.hpp>

#include <numbers>
#include <random>
#include <set>

#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/models/model_registry.hpp"

using namespace ocp_group;

namespace {

Eigen::VectorXd random_vector(std::mt19937_64& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

struct Drifter {  // a point drifting along x with speed control only
  static constexpr const char* kName = "test_drifter";
  static constexpr int kStateSize = 2, kControlSize = 1, kPositionX = 0, kPositionY = 1;
  static constexpr bool kControlAffine = true;
  static constexpr double kSwitchingGain = 1.0;
  static std::vector<std::string> state_names() { return {"x", "y"}; }
  static std::vector<std::string> control_names() { return {"v"}; }
  template <class S>
  static void dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u, Eigen::Matrix<S, 2, 1>& dx) {
    dx[0] = u[0] * x[1];
    dx[1] = S(0.0) * x[0];
  }
};

}  // namespace

TEST_CASE("every built-in model is registered by name", "[models]") {
  const auto names = ModelRegistry::instance().names();
  for (const char* n : {"differential_drive", "unicycle", "double_integrator"}) {
    REQUIRE(std::find(names.begin(), names.end(), n) != names.end());
    REQUIRE(ModelRegistry::instance().find(n)->name() == n);
  }
  REQUIRE(ModelRegistry::instance().find("hovercraft") == nullptr);
}

TEST_CASE("model Jacobians by automatic differentiation match central differences", "[models]") {
  std::mt19937_64 rng(11);
  for (const std::string& name : ModelRegistry::instance().names()) {
    DYNAMIC_SECTION(name) {
      const auto model = ModelRegistry::instance().find(name);
      const int n = model->state_size(), m = model->control_size();
      REQUIRE(static_cast<int>(model->state_names().size()) == n);
      REQUIRE(static_cast<int>(model->control_names().size()) == m);
      for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd x = random_vector(rng, n, 5.0), u = random_vector(rng, m, 10.0);
        Eigen::MatrixXd A, B;
        model->jacobians(x.data(), u.data(), A, B);
        REQUIRE(A.rows() == n);
        REQUIRE(B.cols() == m);
        const double h = 1e-6;
        // Central differences have error O(h²·f''') ≈ 1e-11 here; rounding adds ≈ 1e-16/h = 1e-10.
        for (int k = 0; k < n; ++k) {
          Eigen::VectorXd xp = x, xm = x, fp(n), fm(n);
          xp[k] += h;
          xm[k] -= h;
          model->dynamics(xp.data(), u.data(), fp.data());
          model->dynamics(xm.data(), u.data(), fm.data());
          const Eigen::VectorXd fd = (fp - fm) / (2 * h);
          for (int r = 0; r < n; ++r) REQUIRE(A(r, k) == Approx(fd[r]).margin(1e-7));
        }
        for (int k = 0; k < m; ++k) {
          Eigen::VectorXd up = u, um = u, fp(n), fm(n);
          up[k] += h;
          um[k] -= h;
          model->dynamics(x.data(), up.data(), fp.data());
          model->dynamics(x.data(), um.data(), fm.data());
          const Eigen::VectorXd fd = (fp - fm) / (2 * h);
          for (int r = 0; r < n; ++r) REQUIRE(B(r, k) == Approx(fd[r]).margin(1e-7));
        }
      }
    }
  }
}

TEST_CASE("state_costate and switching equal their automatic-differentiation forms", "[models]") {
  std::mt19937_64 rng(5);
  for (const std::string& name : ModelRegistry::instance().names()) {
    DYNAMIC_SECTION(name) {
      const auto model = ModelRegistry::instance().find(name);
      const int n = model->state_size(), m = model->control_size();
      for (int trial = 0; trial < 50; ++trial) {
        const Eigen::VectorXd x = random_vector(rng, n, 20.0), u = random_vector(rng, m, 10.0),
                              psi = random_vector(rng, n, 1.0);
        Eigen::VectorXd dx1(n), dx2(n), dp1(n), dp2(n), s1(m), s2(m);
        model->state_costate(x.data(), u.data(), psi.data(), dx1.data(), dp1.data());
        model->state_costate_autodiff(x.data(), u.data(), psi.data(), dx2.data(), dp2.data());
        model->switching(x.data(), psi.data(), s1.data());
        model->switching_autodiff(x.data(), psi.data(), s2.data());
        for (int i = 0; i < n; ++i) {
          REQUIRE(dx1[i] == Approx(dx2[i]).margin(1e-12));
          REQUIRE(dp1[i] == Approx(dp2[i]).margin(1e-12));
        }
        for (int i = 0; i < m; ++i) REQUIRE(s1[i] == Approx(s2[i]).margin(1e-12));
      }
    }
  }
}

TEST_CASE("second derivatives of psi'f by nested autodiff match differences of the Jacobians", "[models]") {
  std::mt19937_64 rng(17);
  for (const std::string& name : ModelRegistry::instance().names()) {
    DYNAMIC_SECTION(name) {
      const auto model = ModelRegistry::instance().find(name);
      const int n = model->state_size(), m = model->control_size();
      for (int trial = 0; trial < 10; ++trial) {
        const Eigen::VectorXd x = random_vector(rng, n, 5.0), u = random_vector(rng, m, 10.0),
                              psi = random_vector(rng, n, 1.0);
        ModelSecondOrder d;
        model->hamiltonian_second_order(x.data(), u.data(), psi.data(), d);
        Eigen::MatrixXd A, B;
        model->jacobians(x.data(), u.data(), A, B);
        Eigen::VectorXd f(n);
        model->dynamics(x.data(), u.data(), f.data());
        REQUIRE((d.f - f).norm() < 1e-14);
        REQUIRE((d.A - A).norm() < 1e-14);
        REQUIRE((d.B - B).norm() < 1e-14);
        // ∂h/∂x = Aᵀψ differenced in x and u (central differences, error ≈ 1e-10 at h = 1e-6).
        const double h = 1e-6;
        const auto grad_x = [&](const Eigen::VectorXd& xs, const Eigen::VectorXd& us) {
          Eigen::MatrixXd As, Bs;
          model->jacobians(xs.data(), us.data(), As, Bs);
          return Eigen::VectorXd(As.transpose() * psi);
        };
        for (int k = 0; k < n; ++k) {
          Eigen::VectorXd xp = x, xm = x;
          xp[k] += h;
          xm[k] -= h;
          const Eigen::VectorXd fd = (grad_x(xp, u) - grad_x(xm, u)) / (2 * h);
          for (int r = 0; r < n; ++r) REQUIRE(d.h_xx(r, k) == Approx(fd[r]).margin(1e-7));
        }
        for (int k = 0; k < m; ++k) {
          Eigen::VectorXd up = u, um = u;
          up[k] += h;
          um[k] -= h;
          const Eigen::VectorXd fd = (grad_x(x, up) - grad_x(x, um)) / (2 * h);
          for (int r = 0; r < n; ++r) REQUIRE(d.h_xu(r, k) == Approx(fd[r]).margin(1e-7));
        }
      }
    }
  }
}

TEST_CASE("the differential drive's closed forms are SPEC §3", "[models]") {
  const auto dd = ModelRegistry::instance().find("differential_drive");
  const double x[3] = {1.0, 2.0, 0.7}, u[2] = {3.0, -5.0}, psi[3] = {0.3, -0.4, 0.5};
  double dx[3], dpsi[3], sigma[2];
  dd->state_costate(x, u, psi, dx, dpsi);
  dd->switching(x, psi, sigma);
  const double v = 0.5 * (u[0] + u[1]), w = psi[0] * std::cos(x[2]) + psi[1] * std::sin(x[2]);
  REQUIRE(dx[0] == Approx(v * std::cos(x[2])));
  REQUIRE(dx[1] == Approx(v * std::sin(x[2])));
  REQUIRE(dx[2] == Approx(0.5 * (u[0] - u[1])));
  REQUIRE(dpsi[2] == Approx(v * (psi[0] * std::sin(x[2]) - psi[1] * std::cos(x[2]))));
  REQUIRE(sigma[0] == Approx(w + psi[2]));
  REQUIRE(sigma[1] == Approx(w - psi[2]));
}

TEST_CASE("path_state puts a model on a path: heading along the travel, velocity states", "[models]") {
  const auto drive = ModelRegistry::instance().find("differential_drive");
  const double pi = std::numbers::pi;
  double x[4];
  const double start[3] = {0.0, 0.0, 0.0};
  drive->path_state(start, 1.0, 2.0, 1.0, 1.0, x);  // north-east, forwards
  CHECK(x[0] == 1.0);
  CHECK(x[1] == 2.0);
  CHECK(x[2] == Approx(pi / 4));
  drive->path_state(start, 1.0, 2.0, -1.0, -1.0, x);  // south-west: backwards turns less
  CHECK(x[2] == Approx(pi / 4));
  const double turned[3] = {0.0, 0.0, 2 * pi + 3.0};  // unwrapped next to the start's heading
  drive->path_state(turned, 0.0, 0.0, -1.0, 0.0, x);
  CHECK(x[2] == Approx(3 * pi));
  drive->path_state(start, 0.0, 0.0, 0.0, 0.0, x);  // standing still: the start's heading
  CHECK(x[2] == 0.0);
  const auto unicycle = ModelRegistry::instance().find("unicycle");
  unicycle->path_state(start, 0.0, 0.0, 0.0, 2.0, x);
  CHECK(x[2] == Approx(pi / 2));
  const auto point = ModelRegistry::instance().find("double_integrator");
  const double rest[4] = {0.0, 0.0, 0.0, 0.0};
  point->path_state(rest, 3.0, 4.0, 0.5, -0.25, x);
  CHECK(x[0] == 3.0);
  CHECK(x[1] == 4.0);
  CHECK(x[2] == 0.5);
  CHECK(x[3] == -0.25);
}

TEST_CASE("groups of 1 2 4 and 8 robots assemble their layout and all pairs", "[models][group]") {
  for (int M : {1, 2, 4, 8}) {
    for (const std::string model : {"differential_drive", "double_integrator"}) {
      const Problem p = circle_swap_problem(M, model);
      const Group& g = p.group;
      const int nj = ModelRegistry::instance().find(model)->state_size();
      REQUIRE(g.robot_count() == M);
      REQUIRE(g.state_size() == M * nj);
      REQUIRE(g.control_size() == 2 * M);
      for (int j = 0; j < M; ++j) {
        REQUIRE(g.state_offset(j) == j * nj);
        REQUIRE(g.control_offset(j) == 2 * j);
      }
      REQUIRE(static_cast<int>(g.pairs().size()) == M * (M - 1) / 2);
      std::set<std::pair<int, int>> unique(g.pairs().begin(), g.pairs().end());
      REQUIRE(unique.size() == g.pairs().size());
      for (const auto& [j, k] : g.pairs()) REQUIRE((0 <= j && j < k && k < M));
      const Eigen::VectorXd x0 = g.initial_state();
      REQUIRE(x0.size() == g.state_size());
      REQUIRE(g.terminal_error_sum(g.target_state().data()) == 0.0);
    }
  }
}

TEST_CASE("a group may mix models", "[models][group]") {
  auto dd = ModelRegistry::instance().find("differential_drive");
  auto di = ModelRegistry::instance().find("double_integrator");
  Group g({{"a", dd, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)},
           {"b", di, Eigen::Vector4d(5, 5, 0, 0), Eigen::Vector4d(6, 6, 0, 0), Eigen::Vector2d(-1, -1),
            Eigen::Vector2d(1, 1)}},
          {}, 1.0);
  REQUIRE(g.state_size() == 7);
  REQUIRE(g.state_offset(1) == 3);
  const Eigen::VectorXd x = g.initial_state();
  REQUIRE(x[3] == 5.0);
  REQUIRE(g.nearest_robot_distance(x.data(), 0) == Approx(std::sqrt(50.0)));
}

TEST_CASE("adding a model takes one header and one registration line", "[models]") {
  register_model<Drifter>();
  const auto m = ModelRegistry::instance().find("test_drifter");
  REQUIRE(m);
  double x[2] = {1.0, 3.0}, psi[2] = {2.0, 0.0}, sigma[1];
  m->switching(x, psi, sigma);
  REQUIRE(sigma[0] == Approx(6.0));  // ∂(ψᵀf)/∂u = ψ_x·y
}
