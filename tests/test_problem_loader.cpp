// Problem files: the paper's file loads with the paper's values, the dump reads back the same,
// and every bad file in tests/bad_problems/ is refused naming its file, line, key path and rule.
#include <catch2/catch.hpp>

#include <cmath>

#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

#include "ocp_group/output/output.hpp"
#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/refinement/nlp_status.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

TEST_CASE("the bundled paper problem has the paper's values", "[problem]") {
  const Problem p = load_problem(test::source_path("data/paper_two_robots.yaml"));
  const Group& g = p.group;
  REQUIRE(g.robot_count() == 2);
  REQUIRE(g.state_size() == 6);
  REQUIRE(g.control_size() == 4);
  REQUIRE(g.robot(0).initial == Eigen::Vector3d(0, 0, 0));
  REQUIRE(g.robot(0).target == Eigen::Vector3d(10, 10, 0));
  REQUIRE(g.robot(1).initial == Eigen::Vector3d(10, 10, 0));
  REQUIRE(g.obstacles().size() == 2);
  REQUIRE(g.obstacles()[0].y == 8.0);
  REQUIRE(g.obstacles()[1].radius == 2.0);
  REQUIRE(g.min_distance() == 2.0);
  REQUIRE(p.cost.epsilon == 0.01);
  REQUIRE(p.cost.epsilon0 == 0.1);
  REQUIRE(p.cost.a == 2.0);
  REQUIRE(p.cost.b == 2.0);
  REQUIRE(p.cost.c == 1.0);
  REQUIRE(p.pmp.t_plus == 3.5);
  REQUIRE(p.pmp.shift_lower == -2.0);
  REQUIRE(p.direct.t_plus == 2.5);
  REQUIRE(p.direct.node_count() == 11);
  REQUIRE(p.direct.generations == 1024);
  REQUIRE(p.pmp.generations == 256);
  REQUIRE(p.optimizer.population == 32);
  REQUIRE(p.optimizer.tournament == 7);
  REQUIRE(p.optimizer.planned_evaluations() == 294944);
  REQUIRE(p.integrator.kind == IntegratorKind::kRk4);
  REQUIRE(p.integrator.rk4_dt == 0.01);
}

TEST_CASE("a dumped problem reads back identically", "[problem]") {
  Problem p = load_problem(test::source_path("data/paper_two_robots.yaml"));
  p.optimizer.seed = 12345;
  p.integrator.kind = IntegratorKind::kRk4;
  p.cost.objective = ObjectiveKind::kTerminal;
  p.refine.transcription.mode = ConstraintMode::kHard;
  p.refine.transcription.intervals = 57;
  p.refine.starts = 3;
  p.refine.acceptable_tolerance = 3e-6;
  p.refine.acceptable_iterations = 0;
  const std::string text = problem_yaml(p);
  const Problem q = load_problem_from_string(text, "dump");
  REQUIRE(problem_yaml(q) == text);
  REQUIRE(q.optimizer.seed == 12345);
  REQUIRE(q.integrator.kind == IntegratorKind::kRk4);
  REQUIRE(q.cost.objective == ObjectiveKind::kTerminal);
  REQUIRE(q.refine.transcription.mode == ConstraintMode::kHard);
  REQUIRE(q.refine.transcription.intervals == 57);
  REQUIRE(q.refine.starts == 3);
  REQUIRE(q.refine.acceptable_tolerance == 3e-6);
  REQUIRE(q.refine.acceptable_iterations == 0);
}

TEST_CASE("every bad problem file is refused with file line key path and rule", "[problem]") {
  const std::filesystem::path dir = test::source_path("tests/bad_problems");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line, path, text;
    int marker = -1;
    for (int number = 1; std::getline(in, line); ++number) {
      if (line.rfind("# expect-path: ", 0) == 0) path = line.substr(15);
      if (line.rfind("# expect-text: ", 0) == 0) text = line.substr(15);
      if (line.find("# <-- error") != std::string::npos) marker = number;
    }
    const std::string file = entry.path().string();
    DYNAMIC_SECTION(entry.path().filename().string()) {
      try {
        load_problem(file);
        FAIL("accepted a bad file: " << file);
      } catch (const ProblemError& e) {
        const std::string message = e.what();
        INFO(message);
        REQUIRE_THAT(message, Catch::StartsWith(file + ":"));
        REQUIRE(e.key_path() == path);
        REQUIRE_THAT(message, Catch::Contains(text));
        REQUIRE(e.line() > 0);
        if (marker > 0) REQUIRE(e.line() == marker);
      }
    }
  }
  REQUIRE(files >= 15);
}

TEST_CASE("a missing file is a ProblemError naming it", "[problem]") {
  REQUIRE_THROWS_AS(load_problem("/nonexistent/problem.yaml"), ProblemError);
  REQUIRE_THROWS_WITH(load_problem("/nonexistent/problem.yaml"), Catch::Contains("/nonexistent/problem.yaml"));
}

TEST_CASE("optional sections keep their documented defaults", "[problem]") {
  const std::string minimal = R"(robots:
  - model: double_integrator
    initial: [0, 0, 0, 0]
    target: [1, 0, 0, 0]
    control_lower: [-1, -1]
    control_upper: [1, 1]
obstacles: []
min_distance: 0
epsilon: 0.01
epsilon0: 0.1
weights: {a: 1, b: 1, c: 1}
objective: terminal
)";
  const Problem p = load_problem_from_string(minimal);
  REQUIRE(p.group.robot(0).name == "r1");
  REQUIRE(p.cost.objective == ObjectiveKind::kTerminal);
  // Without pmp/direct sections the time scale follows the layout (time_scale.hpp): a point mass
  // at rest with |a| ≤ 1 per axis (corner |a| = √2) going 1 along x: T = 2·√(1/√2).
  const double T = 2.0 * std::sqrt(1.0 / std::sqrt(2.0));
  REQUIRE(p.pmp.t_plus == Approx(2.5 * T).epsilon(1e-3));
  REQUIRE(p.direct.t_plus == Approx(1.75 * T).epsilon(1e-3));
  REQUIRE(p.direct.dt == Approx(p.direct.t_plus / 10).epsilon(1e-12));
  REQUIRE(p.integrator.kind == IntegratorKind::kRk4);
  REQUIRE(p.optimizer.population == 32);
  REQUIRE(p.integrator.rtol == 1e-6);
}

namespace {
template <class E>
void check_names(std::initializer_list<E> values) {
  std::set<std::string> seen;
  for (const E v : values) {
    const std::string name = enum_name(v);
    INFO(name);
    CHECK(name != "?");
    CHECK(seen.insert(name).second);  // one value, one name
    REQUIRE(enum_from_name<E>(name).has_value());
    CHECK(*enum_from_name<E>(name) == v);
  }
  CHECK(enum_names<E>().size() == values.size());  // no name without a value
  CHECK_FALSE(enum_from_name<E>("no-such-name").has_value());
}
}  // namespace

TEST_CASE("every named enum has one name per value, read and written alike", "[problem]") {
  check_names({Method::kPmp, Method::kDirect});
  check_names({ObjectiveKind::kTime, ObjectiveKind::kTerminal});
  check_names({IntegratorKind::kCvode, IntegratorKind::kRk4});
  check_names({ConstraintMode::kSoft, ConstraintMode::kHard});
  check_names({NlpStatus::kNotRun, NlpStatus::kFailed, NlpStatus::kTooLarge, NlpStatus::kInvalidOption,
               NlpStatus::kOptimal, NlpStatus::kAcceptable, NlpStatus::kIterationLimit, NlpStatus::kTimeLimit,
               NlpStatus::kTinyStep, NlpStatus::kLocallyInfeasible, NlpStatus::kInterrupted, NlpStatus::kFeasiblePoint,
               NlpStatus::kDiverging, NlpStatus::kRestorationFailure, NlpStatus::kStepComputationError,
               NlpStatus::kInvalidNumber, NlpStatus::kTooFewDegreesOfFreedom, NlpStatus::kOutOfMemory,
               NlpStatus::kInternalError});
  check_names({ExtremalUse::kAuto, ExtremalUse::kAlways, ExtremalUse::kNever});
  check_names({IslandTopology::kRing, IslandTopology::kAll});
  // What a problem file is told it may write is the table's list, and the writer writes those names.
  std::string text = problem_yaml(paper_problem());
  const std::string type = std::string("type: ") + to_string(paper_problem().integrator.kind);
  REQUIRE(text.find(type) != std::string::npos);
  text.replace(text.find(type), type.size(), "type: euler");
  REQUIRE_THROWS_WITH(load_problem_from_string(text, "f"), Catch::Contains("unknown integrator 'euler'; allowed: cvode, rk4"));
  Problem p = paper_problem();
  p.refine.extremal = ExtremalUse::kAlways;
  p.islands.topology = IslandTopology::kAll;
  const Problem q = load_problem_from_string(problem_yaml(p), "dump");
  CHECK(q.refine.extremal == ExtremalUse::kAlways);
  CHECK(q.islands.topology == IslandTopology::kAll);
}

TEST_CASE("the search's generations before the refinement follow the group's size unless the file says", "[problem]") {
  CHECK(load_problem(test::source_path("data/paper_two_robots.yaml")).refine.search_generations == 48);
  CHECK(load_problem(test::source_path("data/four_robot_swap.yaml")).refine.search_generations == 48);
  const Problem eight = load_problem(test::source_path("data/eight_robot_circle.yaml"));
  CHECK(eight.refine.search_generations == 4);
  CHECK(default_search_generations(7) == 48);
  CHECK(default_search_generations(8) == 4);
  // Said in the file: kept, whatever the group.
  Problem asked = eight;
  asked.refine.search_generations = 40;
  CHECK(load_problem_from_string(problem_yaml(asked), "dump").refine.search_generations == 40);
}

TEST_CASE("the hard mode's mesh rounds follow the group's size unless the file says", "[problem]") {
  CHECK(default_mesh_rounds(7) == 1);
  CHECK(default_mesh_rounds(8) == 0);
  CHECK(load_problem(test::source_path("data/paper_two_robots.yaml")).refine.mesh_rounds == 1);
  CHECK(load_problem(test::source_path("data/four_robot_swap.yaml")).refine.mesh_rounds == 1);
  const Problem eight = load_problem(test::source_path("data/eight_robot_circle.yaml"));
  CHECK(eight.refine.mesh_rounds == 0);
  // Said in the file: kept, whatever the group.
  Problem asked = eight;
  asked.refine.mesh_rounds = 2;
  CHECK(load_problem_from_string(problem_yaml(asked), "dump").refine.mesh_rounds == 2);
}

TEST_CASE("the starts screened follow the group's size unless the file says", "[problem]") {
  CHECK(default_screen_limit(7) == 12);
  CHECK(default_screen_limit(8) == 6);
  CHECK(default_screen_limit(15) == 6);
  CHECK(default_screen_limit(16) == 4);
  CHECK(load_problem(test::source_path("data/four_robot_swap.yaml")).refine.screen_limit == 12);
  const Problem eight = load_problem(test::source_path("data/eight_robot_circle.yaml"));
  CHECK(eight.refine.screen_limit == 6);
  CHECK(eight.refine.screen_iterations == 150);
  CHECK(eight.refine.screen_probe_iterations == 40);
  CHECK(load_problem(test::source_path("data/four_robot_swap.yaml")).refine.screen_probe_iterations == 0);
  CHECK(default_screen_probe_iterations(7) == 0);
  CHECK(default_screen_probe_iterations(8) == 40);
  CHECK(default_screen_probe_iterations(31) == 40);
  CHECK(default_screen_probe_iterations(32) == 0);
  // Sixteen robots on a circle (the eight-robot file's robots, twice, on a wider circle).
  Problem sixteen = eight;
  std::vector<Robot> robots;
  for (int j = 0; j < 16; ++j) {
    Robot r = eight.group.robot(j % 8);
    r.name = "r" + std::to_string(j + 1);
    const double a = 2.0 * 3.14159265358979 * j / 16.0;
    r.initial[0] = 20.0 * std::cos(a);
    r.initial[1] = 20.0 * std::sin(a);
    r.target[0] = -r.initial[0];
    r.target[1] = -r.initial[1];
    robots.push_back(r);
  }
  sixteen.group = Group(robots, {}, eight.group.min_distance());
  std::string text = problem_yaml(sixteen);
  text = text.substr(0, text.find("refine:"));  // a problem-only file: no refine section
  CHECK(load_problem_from_string(text, "sixteen").refine.screen_limit == 4);
  // Said in the file: kept, whatever the group.
  sixteen.refine.screen_limit = 6;
  CHECK(load_problem_from_string(problem_yaml(sixteen), "dump").refine.screen_limit == 6);
}

TEST_CASE("the functional of SPEC §2 has one formula: P_φ = a·∫μ²φ, P_χ = b·∫μ²χ, F = c·Σδ + P_φ + P_χ, J = t_f + F",
          "[problem]") {
  CostSettings w;
  w.a = 2.0;
  w.b = 3.0;
  w.c = 5.0;
  const CostValue v = cost_value(w, 1.5, 0.1, 0.2, 0.3);
  CHECK(v.p_phi == Approx(0.4));
  CHECK(v.p_chi == Approx(0.9));
  CHECK(v.F == Approx(0.5 + 0.4 + 0.9));
  CHECK(v.J == Approx(1.5 + 1.8));
  // From weighted penalties, as the NLP reports them with the targets reached.
  const CostValue r = weighted_cost(w, 1.5, 0.0, 0.4, 0.9);
  CHECK(r.F == Approx(1.3));
  CHECK(r.J == Approx(2.8));
}
