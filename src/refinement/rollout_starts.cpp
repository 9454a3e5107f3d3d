#include "ocp_group/refinement/rollout_starts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ocp_group/optimizer/modified_soma.hpp"
#include "ocp_group/problem/time_scale.hpp"
#include "ocp_group/refinement/path_trajectory.hpp"
#include "ocp_group/search/route_class.hpp"

namespace ocp_group {

namespace {

// The rollout's value for the SOMA: keys in, rollout_value out.
class RolloutObjective final : public Objective {
 public:
  RolloutObjective(const RouteRollout& rollout, double travel_time, double scale)
      : rollout_(rollout), travel_time_(travel_time), scale_(scale) {}
  double value(std::span<const double> q, Scratch*) const override {
    return rollout_value(rollout_.run(route_choices(rollout_.group(), q)), travel_time_, scale_);
  }

 private:
  const RouteRollout& rollout_;
  double travel_time_, scale_;
};

// Robot j's position at time t, between the plan's steps.
PlanarPoint position_at(const RolloutPlan& plan, int j, double t) {
  const double at = std::max(0.0, t / plan.dt);
  const int i = static_cast<int>(std::floor(at));
  const double w = at - i;
  const PlanarPoint a = plan.at(j, i), b = plan.at(j, i + 1);
  return {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y)};
}

// The direction robot j last moved in before time t (its target's direction before it first
// moves): a waiting robot keeps facing where it was going.
PlanarPoint last_motion(const RolloutPlan& plan, int j, double t) {
  const std::vector<PlanarPoint>& path = plan.positions[j];
  for (int i = std::min<int>(static_cast<int>(t / plan.dt), static_cast<int>(path.size()) - 1); i > 0; --i)
    if (path[i].x != path[i - 1].x || path[i].y != path[i - 1].y)
      return {path[i].x - path[i - 1].x, path[i].y - path[i - 1].y};
  return {path.back().x - path.front().x, path.back().y - path.front().y};
}

}  // namespace

double rollout_value(const RolloutPlan& plan, double travel_time, double scale) {
  const double faults = plan.obstacle_violation + plan.pair_violation + plan.unfinished;
  return plan.makespan + 100.0 * travel_time * faults / scale;
}

std::string rollout_route(const Group& g, const RolloutPlan& plan) {
  const int n = g.state_size();
  std::size_t steps = 0;
  for (const auto& path : plan.positions) steps = std::max(steps, path.size());
  Trajectory t;
  t.state_size = n;
  for (std::size_t i = 0; i < steps; ++i) {
    std::vector<double> row(1 + n, 0.0);
    row[0] = static_cast<double>(i) * plan.dt;
    for (int j = 0; j < g.robot_count(); ++j) {
      const PlanarPoint p = plan.at(j, static_cast<int>(i));
      const RobotModel& model = *g.robot(j).model;
      row[1 + g.state_offset(j) + model.position_x_index()] = p.x;
      row[1 + g.state_offset(j) + model.position_y_index()] = p.y;
    }
    t.rows.push_back(std::move(row));
  }
  return route_class(g, t);
}

std::vector<RolloutProposal> best_rollouts(const Group& g, int count, std::uint64_t seed,
                                           const RolloutSearchSettings& settings) {
  const RouteRollout rollout(g);
  const double travel_time = layout_travel_time(g), scale = g.min_distance() > 0.0 ? g.min_distance() : 1.0;
  const RolloutObjective objective(rollout, travel_time, scale);
  const int dims = route_key_count(g);
  const SearchSpace space{Eigen::VectorXd::Zero(dims), Eigen::VectorXd::Ones(dims)};
  SomaOptions options;
  options.population = settings.population;
  options.generations = settings.generations;
  options.path_length = settings.path_length;
  options.threads = settings.threads;
  options.seed = seed;
  // The plain patterns are in from the start: the search only has to beat them.
  std::vector<Eigen::VectorXd> initial;
  for (bool left : {true, false})
    for (bool reversed : {false, true}) {
      const std::vector<double> keys = uniform_route_keys(g, left, reversed);
      initial.push_back(Eigen::Map<const Eigen::VectorXd>(keys.data(), dims));
    }
  // Every population's best per route class; the walks' points are not archived (they only move
  // the population).
  RouteArchive archive;
  const auto offer = [&](const Eigen::VectorXd& q, double value) {
    archive.offer(rollout_route(g, rollout.run(route_choices(g, {q.data(), static_cast<std::size_t>(dims)}))), value, q);
  };
  const SomaObserver observer = [&](int, const std::vector<Eigen::VectorXd>& population, const std::vector<double>& values) {
    for (std::size_t i = 0; i < population.size(); ++i) offer(population[i], values[i]);
  };
  const SomaProgress progress = [&](const GenerationRecord&, const Eigen::VectorXd&) {
    return !(settings.stop && settings.stop());
  };
  const SomaResult result = ModifiedSoma(options).evolve(objective, space, progress, initial, observer);
  offer(result.best, result.best_value);
  std::vector<RolloutProposal> proposals;
  for (const RouteArchive::Entry& e : archive.best(count)) {
    RolloutProposal p{{e.q.data(), e.q.data() + e.q.size()}, {}, e.value, e.route};
    p.plan = rollout.run(route_choices(g, p.keys));
    proposals.push_back(std::move(p));
  }
  return proposals;
}

StartGuess rollout_start(const Group& g, const RolloutPlan& plan, const std::string& name) {
  const int samples = 40;
  const double t_f = plan.makespan, h = 0.5 * t_f / samples;
  // Positions interpolated between the plan's steps, velocities by central differences over a
  // sample step (which smooths the rollout's corners), a waiting robot facing its last motion.
  const GroupPaths paths = [&](int j, double s) {
    const double t = s * t_f;
    const PlanarPoint p = position_at(plan, j, t), a = position_at(plan, j, t - h), b = position_at(plan, j, t + h);
    double vx = (b.x - a.x) / (2 * h), vy = (b.y - a.y) / (2 * h);
    if (std::hypot(vx, vy) < 1e-9) {
      const PlanarPoint m = last_motion(plan, j, t);
      vx = 1e-12 * m.x;
      vy = 1e-12 * m.y;
    }
    const PlanarPoint last = plan.positions[j].back();
    const Robot& r = g.robot(j);
    const bool parked = last.x == r.target[r.model->position_x_index()] && last.y == r.target[r.model->position_y_index()];
    return PathPoint{p.x, p.y, vx, vy, parked && t >= plan.arrival[j]};
  };
  return {name, std::numeric_limits<double>::quiet_NaN(), trajectory_along_paths(g, t_f, samples, paths, default_path_ease(g.robot_count()))};
}

std::vector<StartGuess> rollout_candidates(const Problem& p, int count, std::uint64_t seed,
                                           const RolloutSearchSettings& settings) {
  std::vector<StartGuess> out;
  if (count <= 0) return out;
  for (const RolloutProposal& proposal : best_rollouts(p.group, count, seed, settings)) {
    if (proposal.plan.makespan <= 0.0) continue;  // nobody needs to move
    out.push_back(rollout_start(p.group, proposal.plan, "rollout_" + std::to_string(out.size() + 1)));
  }
  return out;
}

}  // namespace ocp_group
