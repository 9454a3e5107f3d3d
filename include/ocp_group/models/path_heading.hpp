#pragma once
// The heading of a wheeled robot that follows a path with velocity (vx, vy): along +v or −v
// (driving backwards), whichever is nearer `start` (radians, not wrapped; a guess passes the
// previous sample's heading), and unwrapped next to it, so a guess never asks for a needless half
// turn.
#include <cmath>
#include <numbers>

namespace ocp_group::models {

inline double heading_along(double start, double vx, double vy) {
  if (vx == 0.0 && vy == 0.0) return start;
  constexpr double pi = std::numbers::pi;
  const double forward = std::atan2(vy, vx);
  // Nearest to start modulo π: both travel directions are the same line.
  return start + std::remainder(forward - start, pi);
}

}  // namespace ocp_group::models
