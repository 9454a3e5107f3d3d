#pragma once
// Problems built in code, for tests, benchmarks and as examples of the library API.
#include <string>

#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

// The paper's two-robot problem (SPEC §6), identical to data/paper_two_robots.yaml.
Problem paper_problem();
// M robots of `model` evenly spaced on a circle of radius 8 around (5, 5), each going to the
// antipodal point, with the paper's two obstacles, settings and bounds.
Problem circle_swap_problem(int robots, const std::string& model = "differential_drive");
// A single planar double integrator from (x0, v0) on the x axis to rest at the origin, y at rest,
// no obstacles: the minimum-time problem of SPEC §7 (T* = 2 from (−1, 0)); c = 10.
Problem double_integrator_problem(double x0, double v0);

}  // namespace ocp_group
