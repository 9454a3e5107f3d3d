#include "ocp_group/optimizer/search_space.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace ocp_group {

bool SearchSpace::IsValid(std::string* why) const {
  std::ostringstream err;
  if (lower.size() != upper.size()) err << "lower and upper bounds differ in length; ";
  if (lower.size() == 0) err << "the search space is empty; ";
  for (int i = 0; i < std::min(lower.size(), upper.size()); ++i)
    if (!(lower[i] <= upper[i]) || !std::isfinite(lower[i]) || !std::isfinite(upper[i]))
      err << "component " << i << " has bounds [" << lower[i] << ", " << upper[i] << "]; ";
  if (sphere_size < 0 || sphere_begin < 0 || sphere_begin + sphere_size > lower.size())
    err << "sphere block [" << sphere_begin << ", " << sphere_begin + sphere_size << ") lies outside the vector; ";
  const std::string s = err.str();
  if (why) *why = s.empty() ? "" : s.substr(0, s.size() - 2);
  return s.empty();
}

void SearchSpace::project(double* q) const {
  const int d = dimension();
  double norm2 = 0.0;
  for (int i = sphere_begin; i < sphere_begin + sphere_size; ++i) norm2 += q[i] * q[i];
  if (sphere_size > 0) {
    if (norm2 > 0.0 && std::isfinite(norm2)) {
      const double inv = 1.0 / std::sqrt(norm2);
      for (int i = sphere_begin; i < sphere_begin + sphere_size; ++i) q[i] *= inv;
    } else {  // degenerate: fall back to the first axis so the point stays on the sphere
      for (int i = sphere_begin; i < sphere_begin + sphere_size; ++i) q[i] = 0.0;
      q[sphere_begin] = 1.0;
    }
  }
  for (int i = 0; i < d; ++i) {
    if (i >= sphere_begin && i < sphere_begin + sphere_size) continue;
    q[i] = std::clamp(q[i], lower[i], upper[i]);
  }
}

std::vector<std::vector<double>> sample_uniform(const SearchSpace& space, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> out(count, std::vector<double>(space.dimension()));
  for (auto& q : out) {
    for (int i = 0; i < space.dimension(); ++i) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      q[i] = space.lower[i] + u * (space.upper[i] - space.lower[i]);
    }
    space.project(q.data());
  }
  return out;
}

}  // namespace ocp_group
