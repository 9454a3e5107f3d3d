// Validation belongs to the types: a Problem built in code is refused by the same rules as a file,
// by IsValid, by the evaluators and by solve(), and every bound on work names its limit.
#include <catch2/catch.hpp>

#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/solve.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {
Problem paper() { return load_problem(test::source_path("data/paper_two_robots.yaml")); }

std::string why_invalid(const Problem& p) {
  std::string why;
  REQUIRE_FALSE(p.IsValid(&why));
  return why;
}
}  // namespace

TEST_CASE("the paper's problem and every settings default are valid", "[validation]") {
  std::string why;
  REQUIRE(paper().IsValid(&why));
  REQUIRE(why.empty());
  REQUIRE(CostSettings{}.IsValid(&why));
  REQUIRE(PmpSettings{}.IsValid(&why));
  REQUIRE(DirectSettings{}.IsValid(&why));
  REQUIRE(SomaOptions{}.IsValid(&why));
  REQUIRE(IntegratorSettings{}.IsValid(&why));
}

TEST_CASE("a problem built in code gets the loader's refusal, naming the key and the limit", "[validation]") {
  struct Case {
    const char* name;
    void (*edit)(Problem&);
    const char* text;
  };
  const Case cases[] = {
      {"tiny direct dt", [](Problem& p) { p.direct.dt = 1e-9; }, "direct.dt gives"},
      {"huge direct t_plus", [](Problem& p) { p.direct.t_plus = 1e9; }, "direct.time_shift_bounds"},
      {"huge path length", [](Problem& p) { p.optimizer.path_length = 1e308; }, "steps per walk (limit"},
      {"tiny step", [](Problem& p) { p.optimizer.step = 1e-300; }, "steps per walk (limit"},
      {"tiny rk4_dt", [](Problem& p) { p.integrator.rk4_dt = 1e-300; }, "integrator.rk4_dt gives"},
      {"tiny stop_check_dt",
       [](Problem& p) {
         p.integrator.kind = IntegratorKind::kCvode;
         p.integrator.stop_check_dt = 1e-300;
       },
       "integrator.stop_check_dt gives"},
      {"huge pmp t_plus", [](Problem& p) { p.pmp.t_plus = 1e308; }, "pmp.time_shift_bounds"},
      {"huge upper shift", [](Problem& p) { p.pmp.shift_upper = 1e308; }, "longest simulation (limit 1000 s)"},
      {"tiny output_dt",
       [](Problem& p) {
         p.integrator.kind = IntegratorKind::kCvode;
         p.integrator.output_dt = 1e-300;
       },
       "integrator.output_dt gives"},
      {"tournament above population", [](Problem& p) { p.optimizer.tournament = 2147483647; }, "optimizer.tournament"},
      {"migrants as many as the population", [](Problem& p) { p.islands.migrants = 32; }, "islands.migrants must be below"},
      {"migration interval zero", [](Problem& p) { p.islands.migration_interval = 0; }, "islands.migration_interval must be >= 1"},
      {"population times search dimension",
       [](Problem& p) {
         p.optimizer.population = 100000;
         p.direct.dt = 0.001;
       },
       "numbers to hold (limit"},
      {"negative epsilon", [](Problem& p) { p.cost.epsilon = -5; }, "epsilon must be > 0"},
      {"NaN weight", [](Problem& p) { p.cost.b = std::nan(""); }, "weights.b"},
      {"robot name with a comma", [](Problem& p) { auto robots = p.group.robots();
                                                   robots[0].name = "r,1";
                                                   p.group = Group(robots, p.group.obstacles(), 2.0); },
       "robots[0].name must be"},
      {"duplicate robot names", [](Problem& p) { auto robots = p.group.robots();
                                                 robots[1].name = robots[0].name;
                                                 p.group = Group(robots, p.group.obstacles(), 2.0); },
       "names two robots"},
      {"start inside an obstacle", [](Problem& p) { auto robots = p.group.robots();
                                                    robots[0].initial << 5, 8, 0;
                                                    p.group = Group(robots, p.group.obstacles(), 2.0); },
       "starts inside an obstacle"},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.name) {
      Problem p = paper();
      c.edit(p);
      const std::string why = why_invalid(p);
      REQUIRE_THAT(why, Catch::Contains(c.text));
      for (Method m : {Method::kPmp, Method::kDirect}) {
        REQUIRE_THROWS_WITH(make_evaluator(p, m), Catch::Contains(c.text));
        REQUIRE_THROWS_AS(solve(p, m), std::invalid_argument);
      }
    }
  }
}

TEST_CASE("steps per walk is counted without a loop over the steps", "[validation]") {
  SomaOptions o;
  REQUIRE(o.steps_per_walk() == 36);  // the paper's n_s
  o.step = 0.5;
  o.path_length = 2.0;
  REQUIRE(o.steps_per_walk() == 3);  // 0.5, 1.0, 1.5 < 2
  o.step = 1e-300;
  REQUIRE(o.steps_per_walk() == 0);  // beyond the limit: refused by IsValid, never counted
  std::string why;
  REQUIRE_FALSE(o.IsValid(&why));
}

TEST_CASE("an evaluated vector must be finite and inside the method's box", "[validation]") {
  const Problem p = paper();
  const auto pmp = make_evaluator(p, Method::kPmp);
  std::vector<double> q(pmp->dimension(), 0.1);
  std::string why;
  REQUIRE(pmp->IsAdmissible(q, &why));
  q[6] = -3.0;  // q_T below its lower bound -2: a negative final time
  REQUIRE_FALSE(pmp->IsAdmissible(q, &why));
  REQUIRE_THAT(why, Catch::Contains("outside the pmp search box"));
  q[6] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_FALSE(pmp->IsAdmissible(q, &why));
  REQUIRE_THAT(why, Catch::Contains("finite"));
  q[6] = std::numeric_limits<double>::infinity();
  REQUIRE_FALSE(pmp->IsAdmissible(q, &why));
  REQUIRE_THROWS_AS(evaluate_vector(p, Method::kPmp, Eigen::Map<Eigen::VectorXd>(q.data(), q.size())),
                    std::invalid_argument);
}
