#pragma once
#include <cstdlib>
#include <string>
#include <vector>

#include "ocp_group/search_space.hpp"

namespace ocp_group::test {

inline std::string source_path(const std::string& relative) { return std::string(OCP_GROUP_SOURCE_DIR) + "/" + relative; }

inline std::vector<std::vector<double>> random_points(const SearchSpace& space, int count, unsigned seed) {
  return sample_uniform(space, count, seed);
}

// True when the tests run under the sanitizers (slower): long statistical tests use fewer trials.
inline bool sanitized() { return std::getenv("OCP_GROUP_SANITIZED") != nullptr; }

}  // namespace ocp_group::test
