#pragma once
#include <random>
#include <string>
#include <vector>

#include "ocp_group/search_space.hpp"

namespace ocp_group::test {

inline std::string source_path(const std::string& relative) { return std::string(OCP_GROUP_SOURCE_DIR) + "/" + relative; }

// Random points of a search space (sphere block normalised), reproducible by seed.
inline std::vector<std::vector<double>> random_points(const SearchSpace& space, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> out(count, std::vector<double>(space.dimension()));
  for (auto& q : out) {
    for (int i = 0; i < space.dimension(); ++i) q[i] = space.lower[i] + u(rng) * (space.upper[i] - space.lower[i]);
    space.project(q.data());
  }
  return out;
}

// True when the tests run under the sanitizers (slower): long statistical tests use fewer trials.
inline bool sanitized() { return std::getenv("OCP_GROUP_SANITIZED") != nullptr; }

}  // namespace ocp_group::test
