#pragma once
// Collision-aware starts for the refinement: the modified SOMA searches the route keys of
// route_rollout.hpp (priority order, sides of the obstacles, paces, dodge sides) for fast rollouts
// that keep clear, and the best of distinct route classes become StartGuesses ("rollout_1", …), so
// that the NLP starts from routes round the obstacles rather than straight lines through them.
#include <cstdint>
#include <string>
#include <vector>

#include "ocp_group/problem/problem.hpp"
#include "ocp_group/refinement/geometric_starts.hpp"
#include "ocp_group/refinement/route_rollout.hpp"

namespace ocp_group {

// A short search: it only has to find clear routes, the NLP shortens them. Measured on the
// eight-robot circle over seeds 1–4: 12 × 4 gives a best makespan of 2.24 (worst 2.33) in 0.5 s on
// one thread; 24 × 12 gives 2.21 in 3 s, 12 × 4 with walks of 3 gives 2.41 in 0.2 s.
struct RolloutSearchSettings {
  int population = 12;
  int generations = 4;
  double path_length = 8.0;  // the SOMA's walk length (its step stays the paper's)
  int threads = 1;  // the SOMA's threads (0: the machine's); the result does not depend on them
  // Polled after every generation (a generation is 1–2 s at 16 robots): true ends the search with
  // the proposals found so far.
  StopRequest stop;
};

// One searched rollout: its keys, its plan, the search's value of it and its route class.
struct RolloutProposal {
  std::vector<double> keys;
  RolloutPlan plan;
  double value = 0.0;
  std::string route;
};

// What the search minimises: the makespan plus, per unit of the layout's distance d, a hundred
// straight-run times for each of the worst obstacle penetration, pair intrusion and distance left
// unfinished, so that any collision-free rollout beats any colliding one of sane length.
double rollout_value(const RolloutPlan& plan, double travel_time, double scale);

// The route class (search/route_class.hpp) of a rollout's positions.
std::string rollout_route(const Group& group, const RolloutPlan& plan);

// The best rollouts of at most `count` distinct route classes, best first, from a SOMA seeded with
// the uniform patterns (all left or all right, index or reverse order). Same seed ⇒ same proposals.
std::vector<RolloutProposal> best_rollouts(const Group& group, int count, std::uint64_t seed,
                                           const RolloutSearchSettings& settings = {});

// A rollout as a refinement start over its makespan: positions sampled from the plan, states and
// controls through trajectory_along_paths (path_trajectory.hpp).
StartGuess rollout_start(const Group& group, const RolloutPlan& plan, const std::string& name);

// best_rollouts of the problem's group as starts "rollout_1", "rollout_2", …, best first.
std::vector<StartGuess> rollout_candidates(const Problem& problem, int count, std::uint64_t seed,
                                           const RolloutSearchSettings& settings = {});

}  // namespace ocp_group
