// The direct method: the paper's printed 45-parameter vector replays, the control is the
// piecewise-linear clipped node function, and an analytic case matches to 1e-8.
#include <catch2/catch.hpp>

#include "ocp_group/evaluation/direct_evaluator.hpp"
#include "ocp_group/evaluation/indirect_evaluator.hpp"
#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;


TEST_CASE("the paper's direct vector replays to t_f = 2.040", "[direct]") {
  Problem p = load_problem(test::source_path("data/paper_two_robots.yaml"));
  for (IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kRk4}) {
    DYNAMIC_SECTION(to_string(kind)) {
      p.integrator.kind = kind;
      p.integrator.rk4_dt = 0.01;
      const DirectEvaluator ev(p);
      REQUIRE(ev.dimension() == 45);
      REQUIRE(ev.node_count() == 11);
      auto s = ev.make_scratch();
      const Evaluation e = ev.evaluate(test::kPaperDirect, *s);
      INFO("t_f " << e.t_f << " sum_delta " << e.sum_delta << " F " << e.F << " " << e.message);
      REQUIRE(e.status == EvaluationStatus::kEarlyStop);
      REQUIRE(e.t_f == Approx(2.040).margin(0.005));
      REQUIRE(e.sum_delta < 0.01);
      REQUIRE(e.F > 0.004);
      REQUIRE(e.F < 0.012);
      REQUIRE(e.p_chi == 0.0);
      REQUIRE(e.p_phi > 0.0);  // robot 1 cuts into the upper obstacle
    }
  }
}

TEST_CASE("direct controls: node values at nodes linear between clipped held after the last", "[direct]") {
  const Problem p = paper_problem();
  const DirectEvaluator ev(p);
  const auto q = test::random_points(ev.search_space(), 1, 8)[0];
  const int K = ev.node_count();
  const double dt = p.direct.dt;
  double u[4], ua[4], ub[4];
  for (int k = 0; k < K; ++k) {
    ev.control_at(q, k * dt, u);
    for (int c = 0; c < 4; ++c) REQUIRE(u[c] == Approx(std::clamp(q[c * K + k], -10.0, 10.0)).margin(1e-12));
  }
  for (int k = 0; k + 1 < K; ++k)
    for (double s : {0.1, 0.37, 0.5, 0.93}) {
      ev.control_at(q, (k + s) * dt, u);
      for (int c = 0; c < 4; ++c) {
        const double raw = q[c * K + k] + s * (q[c * K + k + 1] - q[c * K + k]);
        REQUIRE(u[c] == Approx(std::clamp(raw, -10.0, 10.0)).margin(1e-12));
        REQUIRE(u[c] >= -10.0);
        REQUIRE(u[c] <= 10.0);
      }
    }
  ev.control_at(q, (K - 1) * dt + 0.4, ua);
  ev.control_at(q, (K - 1) * dt + 0.7, ub);
  for (int c = 0; c < 4; ++c) REQUIRE(ua[c] == ub[c]);
}

TEST_CASE("double integrator under a piecewise-linear control matches the analytic solution", "[direct]") {
  // x(0) = 0, v(0) = 0 on the x axis; u linear between nodes with slopes s_k:
  // v and x are the exact integrals of a piecewise-linear u, summed node by node.
  for (IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kRk4}) {
    DYNAMIC_SECTION(to_string(kind)) {
      Problem p = double_integrator_problem(0.0, 0.0);
      p.group = Group({{"m", p.group.robot(0).model, Eigen::Vector4d(0, 0, 0, 0), Eigen::Vector4d(100, 100, 0, 0),
                        Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5)}},
                      {}, 0.0);
      p.direct.t_plus = 1.0;
      p.direct.dt = 0.25;
      p.direct.shift_lower = -0.5;
      p.direct.shift_upper = 0.5;
      p.integrator.kind = kind;
      p.integrator.rtol = 1e-12;
      p.integrator.atol = 1e-14;
      p.integrator.rk4_dt = 0.01;  // RK4 is exact for this polynomial right-hand side
      const DirectEvaluator ev(p);
      REQUIRE(ev.node_count() == 5);
      std::vector<double> q = {0.5, 2.0, -1.0, 3.0, 1.5,   // ax nodes
                               -1.0, 0.0, 1.0, -2.0, 0.0,  // ay nodes
                               0.2};                        // q_T: simulate to 1.2 s, last node held after 1.0
      auto s = ev.make_scratch();
      Trajectory tr;
      const Evaluation e = ev.evaluate(q, *s, &tr);
      REQUIRE(e.status == EvaluationStatus::kTimeLimit);
      REQUIRE(e.t_f == Approx(1.2).margin(1e-12));
      auto exact = [&](int axis) {
        double x = 0.0, v = 0.0;
        const double* nodes = q.data() + 5 * axis;
        for (int k = 0; k < 4; ++k) {
          const double a0 = nodes[k], slope = (nodes[k + 1] - nodes[k]) / 0.25, h = 0.25;
          x += v * h + a0 * h * h / 2 + slope * h * h * h / 6;
          v += a0 * h + slope * h * h / 2;
        }
        const double h = 0.2;  // held at the last node's value
        x += v * h + nodes[4] * h * h / 2;
        v += nodes[4] * h;
        return std::pair{x, v};
      };
      const auto& last = tr.rows.back();
      for (int axis = 0; axis < 2; ++axis) {
        const auto [x, v] = exact(axis);
        REQUIRE(last[1 + axis] == Approx(x).margin(1e-8));
        REQUIRE(last[3 + axis] == Approx(v).margin(1e-8));
      }
    }
  }
}

TEST_CASE("the direct search vector has K values per control and a time shift", "[direct]") {
  const Problem p = paper_problem();
  const DirectEvaluator ev(p);
  REQUIRE(ev.dimension() == 45);
  REQUIRE(ev.search_space().sphere_size == 0);
  REQUIRE(ev.search_space().lower[0] == -20.0);
  REQUIRE(ev.search_space().upper[43] == 20.0);
  REQUIRE(ev.search_space().lower[44] == -0.8);
  REQUIRE(ev.search_space().upper[44] == 0.8);
  REQUIRE(ev.parameter_names()[11] == "r1.u2[0]");
}

TEST_CASE("the search layout says where the evaluators read each component", "[direct][indirect]") {
  const Problem p = paper_problem();  // 2 robots, n = 6, m = 4, K = 11
  const DirectEvaluator direct(p);
  const SearchLayout dl = direct.layout();
  REQUIRE(dl.dimension() == direct.dimension());
  REQUIRE(dl.time_index() == 44);
  const std::vector<std::string> dn = direct.parameter_names();
  REQUIRE(dn[dl.time_index()] == "q_T");
  REQUIRE(dn[dl.node_index(0, 3)] == "r1.u1[3]");
  REQUIRE(dn[dl.node_index(3, 10)] == "r2.u2[10]");
  REQUIRE(direct.search_space().lower[dl.time_index()] == p.direct.shift_lower);
  // The control reads component c's node k where the layout puts it: one value set, one control moves.
  std::vector<double> q(dl.dimension(), 0.0);
  q[dl.node_index(2, 0)] = 3.5;
  std::vector<double> u(4);
  direct.control_at(q, 0.0, u.data());
  REQUIRE(u == std::vector<double>{0.0, 0.0, 3.5, 0.0});

  const IndirectEvaluator pmp(p);
  const SearchLayout pl = pmp.layout();
  REQUIRE(pl.dimension() == pmp.dimension());
  const std::vector<std::string> pn = pmp.parameter_names();
  REQUIRE(pn[pl.costate_index(4)] == "r2.psi_y(0)");
  REQUIRE(pn[pl.time_index()] == "q_T");
  REQUIRE(pn[pl.special_index(1)] == "r1.special_u2");
  REQUIRE(pmp.search_space().sphere_begin == pl.costate_index(0));
  REQUIRE(pmp.search_space().upper[pl.special_index(3)] == p.group.control_upper()[3]);
}
