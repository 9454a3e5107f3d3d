#pragma once
// The box an optimizer searches, with an optional block of components kept on the unit sphere.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

namespace ocp_group {

struct SearchSpace {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  int sphere_begin = 0;  // components [sphere_begin, sphere_begin + sphere_size) have unit norm
  int sphere_size = 0;

  int dimension() const { return static_cast<int>(lower.size()); }
  bool IsValid(std::string* why) const;
  // Clip the box components and normalise the sphere block, in place.
  void project(double* q) const;
};

// `count` points uniform in the box (sphere block normalised), reproducible from `seed`.
std::vector<std::vector<double>> sample_uniform(const SearchSpace& space, int count, std::uint64_t seed);

}  // namespace ocp_group
