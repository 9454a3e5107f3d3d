#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>

#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/problem/time_scale.hpp"
#include "ocp_group/refinement/geometric_starts.hpp"
#include "ocp_group/refinement/path_trajectory.hpp"
#include "ocp_group/refinement/rollout_starts.hpp"
#include "ocp_group/refinement/route_rollout.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

struct Room {
  double obstacle = std::numeric_limits<double>::infinity();  // least distance to an obstacle's edge
  double pair = std::numeric_limits<double>::infinity();      // least distance between two robots
};

// Measured from the positions themselves, not from the plan's own figures.
Room room_of(const Group& g, const RolloutPlan& plan) {
  Room room;
  std::size_t steps = 0;
  for (const auto& path : plan.positions) steps = std::max(steps, path.size());
  for (std::size_t i = 0; i < steps; ++i) {
    for (int j = 0; j < g.robot_count(); ++j)
      for (const CircularObstacle& o : g.obstacles()) {
        const PlanarPoint p = plan.at(j, static_cast<int>(i));
        room.obstacle = std::min(room.obstacle, std::hypot(p.x - o.x, p.y - o.y) - o.radius);
      }
    for (const auto& [a, b] : g.pairs()) {
      const PlanarPoint p = plan.at(a, static_cast<int>(i)), q = plan.at(b, static_cast<int>(i));
      room.pair = std::min(room.pair, std::hypot(p.x - q.x, p.y - q.y));
    }
  }
  return room;
}

// The same for a trajectory's rows (positions of the stacked states).
Room room_of(const Group& g, const Trajectory& t) {
  Room room;
  for (const auto& row : t.rows) {
    for (int j = 0; j < g.robot_count(); ++j) room.obstacle = std::min(room.obstacle, g.obstacle_clearance(row.data() + 1, j));
    for (int j = 0; j < g.robot_count(); ++j) room.pair = std::min(room.pair, g.nearest_robot_distance(row.data() + 1, j));
  }
  return room;
}

bool ends_at_targets(const Group& g, const RolloutPlan& plan) {
  for (int j = 0; j < g.robot_count(); ++j) {
    const Robot& r = g.robot(j);
    const PlanarPoint p = plan.positions[j].back();
    if (p.x != r.target[r.model->position_x_index()] || p.y != r.target[r.model->position_y_index()]) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("A rollout of the paper's swap keeps clear of both obstacles and of each other", "[rollout]") {
  const Problem p = load_problem(test::source_path("data/paper_two_robots.yaml"));
  const RouteRollout rollout(p.group);
  for (bool left : {true, false}) {
    const std::vector<double> keys = uniform_route_keys(p.group, left, false);
    const RolloutPlan plan = rollout.run(route_choices(p.group, keys));
    const Room room = room_of(p.group, plan);
    INFO("left " << left << ": obstacle room " << room.obstacle << ", pair distance " << room.pair);
    CHECK(plan.collision_free());
    CHECK(room.obstacle >= 0.0);
    CHECK(room.pair >= p.group.min_distance());
    CHECK(ends_at_targets(p.group, plan));
    // Round the obstacles at the robots' speed: longer than the straight run, not by much.
    CHECK(plan.makespan > layout_travel_time(p.group));
    CHECK(plan.makespan < 2.0 * layout_travel_time(p.group));
  }
}

TEST_CASE("Route keys decode into an order, sides, paces and dodge sides", "[rollout]") {
  const Problem p = load_problem(test::source_path("data/paper_two_robots.yaml"));
  REQUIRE(route_key_count(p.group) == 2 * (3 + 2));
  const std::vector<double> keys = {0.9, 0.1, 0.2, 0.7, 0.5, 0.4, 0.0, 1.0, 0.3, 0.6};
  const RouteChoices c = route_choices(p.group, keys);
  CHECK(c.order == std::vector<int>{1, 0});
  CHECK(c.side == std::vector<signed char>{1, -1, -1, 1});
  CHECK(c.pace == std::vector<double>{0.5, 1.0});
  CHECK(c.dodge == std::vector<signed char>{1, -1});
}

TEST_CASE("On the eight-robot circle the search finds a collision-free rollout where straight lines collide",
          "[rollout]") {
  const Problem p = load_problem(test::source_path("data/eight_robot_circle.yaml"));
  const Group& g = p.group;
  const double d = g.min_distance();
  const Room straight = room_of(g, straight_line_candidates(p, 1.25 * layout_travel_time(g)).front().trajectory);
  CHECK((straight.obstacle < 0.0 || straight.pair < d));
  const std::vector<RolloutProposal> proposals = best_rollouts(g, 3, 7);
  REQUIRE(!proposals.empty());
  const RolloutProposal& best = proposals.front();
  const Room room = room_of(g, best.plan);
  INFO("best makespan " << best.plan.makespan << ", obstacle room " << room.obstacle << ", pair distance " << room.pair);
  CHECK(best.plan.collision_free());
  CHECK(room.obstacle >= 0.0);
  CHECK(room.pair >= d);
  CHECK(ends_at_targets(g, best.plan));
  for (std::size_t k = 1; k < proposals.size(); ++k) {
    CHECK(proposals[k].value >= proposals[k - 1].value);
    for (std::size_t l = 0; l < k; ++l) CHECK(proposals[k].route != proposals[l].route);
  }
}

TEST_CASE("Rollout proposals are the same for the same seed, on any number of threads", "[rollout]") {
  const Problem p = load_problem(test::source_path("data/eight_robot_circle.yaml"));
  const std::vector<RolloutProposal> a = best_rollouts(p.group, 3, 11, {.threads = 1, .stop = {}});
  const std::vector<RolloutProposal> b = best_rollouts(p.group, 3, 11, {.threads = 2, .stop = {}});
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(a[k].keys == b[k].keys);
    CHECK(a[k].route == b[k].route);
    CHECK(a[k].value == b[k].value);
  }
}

TEST_CASE("Rollout starts run from the initial states to the targets over their makespan", "[rollout]") {
  const Problem p = load_problem(test::source_path("data/eight_robot_circle.yaml"));
  const Group& g = p.group;
  const std::vector<StartGuess> starts = rollout_candidates(p, 2, 3);
  REQUIRE(!starts.empty());
  const Eigen::VectorXd x0 = g.initial_state(), xf = g.target_state();
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const Trajectory& t = starts[k].trajectory;
    CHECK(starts[k].route == "rollout_" + std::to_string(k + 1));
    REQUIRE(t.state_size == g.state_size());
    REQUIRE(t.control_size == g.control_size());
    REQUIRE(t.rows.size() == 41);
    CHECK(t.rows.front()[0] == 0.0);
    CHECK(t.rows.back()[0] > layout_travel_time(g));
    for (int i = 0; i < g.state_size(); ++i) {
      CHECK(t.rows.front()[1 + i] == x0[i]);
      CHECK(t.rows.back()[1 + i] == xf[i]);
    }
    // Controls inside the box.
    const Eigen::VectorXd lo = g.control_lower(), hi = g.control_upper();
    for (const auto& row : t.rows)
      for (int i = 0; i < g.control_size(); ++i) {
        CHECK(row[1 + g.state_size() + i] >= lo[i]);
        CHECK(row[1 + g.state_size() + i] <= hi[i]);
      }
  }
}

TEST_CASE("refine.rollout_starts is read and checked", "[rollout]") {
  const std::string path = test::source_path("data/paper_two_robots.yaml");
  CHECK(load_problem(path).refine.rollout_starts == 3);
  std::ifstream file(path);
  const std::string base((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  CHECK(load_problem_from_string(base + "refine: {rollout_starts: 0}\n").refine.rollout_starts == 0);
  CHECK_THROWS_WITH(load_problem_from_string(base + "refine: {rollout_starts: 17}\n"),
                    Catch::Contains("rollout_starts must be in [0, 16]"));
  const Problem p = load_problem(path);
  CHECK(rollout_candidates(p, 0, 1).empty());
}

// Not part of the suite: how long one rollout and one search take (run with "[.rollout_timing]";
// OCP_GROUP_ROLLOUT_TIMING may name one more problem file, e.g. one of bench/scale_layouts.py's).
TEST_CASE("Rollout timing", "[.rollout_timing]") {
  std::vector<std::string> files = {test::source_path("data/paper_two_robots.yaml"),
                                    test::source_path("data/eight_robot_circle.yaml")};
  if (const char* more = std::getenv("OCP_GROUP_ROLLOUT_TIMING")) files.push_back(more);
  for (const std::string& file : files) {
    const Problem p = load_problem(file);
    const RouteRollout rollout(p.group);
    const std::vector<std::vector<double>> keys =
        test::random_points({Eigen::VectorXd::Zero(route_key_count(p.group)), Eigen::VectorXd::Ones(route_key_count(p.group))}, 500, 5);
    int clean = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const auto& k : keys) clean += rollout.run(route_choices(p.group, k)).collision_free();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto search_start = std::chrono::steady_clock::now();
    const std::vector<RolloutProposal> best = best_rollouts(p.group, 3, 1);
    const double search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - search_start).count();
    std::printf("%s: %.1f us per rollout (%d of %zu random keys collision-free), dt %.4f; search %.3f s, best %.4f (makespan %.4f)\n",
                file.c_str(), 1e6 * seconds / keys.size(), clean, keys.size(), rollout.dt(), search_seconds,
                best.empty() ? 0.0 : best.front().value, best.empty() ? 0.0 : best.front().plan.makespan);
  }
}

TEST_CASE("A stop ends the rollout search after its generation, with the proposals found so far", "[rollout]") {
  const Problem p = load_problem(test::source_path("data/eight_robot_circle.yaml"));
  int polls = 0;
  RolloutSearchSettings settings;
  settings.generations = 50;
  settings.stop = [&polls] { return ++polls >= 2; };  // stop at the second look (generation 1)
  const std::vector<RolloutProposal> stopped = best_rollouts(p.group, 3, 7, settings);
  CHECK(polls == 2);
  REQUIRE_FALSE(stopped.empty());  // the initial population's patterns at least
  for (const RolloutProposal& r : stopped) CHECK(ends_at_targets(p.group, r.plan));
}

TEST_CASE("A path guess turns in gently at both ends and follows a bend without flipping", "[rollout]") {
  // One wheeled robot facing north whose path runs east 6 m, then bends north-west (more than 90°
  // from its start heading, so a heading taken nearest the start's would flip by π), and whose
  // target heading is east again. Before, the guess turned at once: π/2 in the first sample step,
  // π at the bend and about 3π/4 in the last.
  std::string yaml = test::one_robot_past_obstacle("[30, 30]", 1.0);
  yaml.replace(yaml.find("initial: [0, 0, 0]"), 18, "initial: [0, 0, 1.5707963267948966]");
  yaml.replace(yaml.find("target: [6, 0, 0]"), 17, "target: [3, 3, 0]");
  const Group& g = load_problem_from_string(yaml).group;
  const int samples = 40;
  const GroupPaths path = [](int, double s) {
    PathPoint p;
    if (s <= 0.5) {  // east
      p.x = 12.0 * s;
      p.vx = 1.0;
    } else {  // north-west to (3, 3)
      p.x = 6.0 - 6.0 * (s - 0.5);
      p.y = 6.0 * (s - 0.5);
      p.vx = -1.0;
      p.vy = 1.0;
    }
    p.at_target = s >= 1.0;
    return p;
  };
  const Trajectory t = trajectory_along_paths(g, 4.0, samples, path, 0.35);
  REQUIRE(t.rows.size() == samples + 1);
  CHECK(t.rows.front()[3] == 1.5707963267948966);
  CHECK(t.rows.back()[3] == 0.0);
  double largest_turn = 0.0;
  for (int i = 0; i < samples; ++i) largest_turn = std::max(largest_turn, std::abs(t.rows[i + 1][3] - t.rows[i][3]));
  // Driven backwards after the bend (the nearer branch), the path's own bend is π/4 in one sample;
  // the ends' turns, π/2 and π/4, are spread over 14 samples each. Nothing may ask for more.
  CHECK(largest_turn <= 0.786);
  // Positions stay on the path.
  for (int i = 1; i < samples; ++i) {
    const PathPoint p = path(0, static_cast<double>(i) / samples);
    CHECK(t.rows[i][1] == p.x);
    CHECK(t.rows[i][2] == p.y);
  }
}
