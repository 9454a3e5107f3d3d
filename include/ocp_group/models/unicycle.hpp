#pragma once
// Unicycle with forward speed v and turn rate omega as controls.
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "ocp_group/models/path_heading.hpp"

namespace ocp_group::models {

struct Unicycle {
  static constexpr const char* kName = "unicycle";
  static constexpr int kStateSize = 3;  // x, y, theta
  static constexpr int kControlSize = 2;  // v, omega
  static constexpr int kPositionX = 0;
  static constexpr int kPositionY = 1;
  static constexpr bool kControlAffine = true;
  static constexpr double kSwitchingGain = 1.0;
  static std::vector<std::string> state_names() { return {"x", "y", "theta"}; }
  static std::vector<std::string> control_names() { return {"v", "omega"}; }

  static void path_state(const double* start, double px, double py, double vx, double vy, double* x) {
    x[0] = px;
    x[1] = py;
    x[2] = heading_along(start[2], vx, vy);
  }

  template <class S>
  static void dynamics(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u,
                       Eigen::Matrix<S, 3, 1>& dx) {
    using std::cos;
    using std::sin;
    dx[0] = u[0] * cos(x[2]);
    dx[1] = u[0] * sin(x[2]);
    dx[2] = u[1];
  }
};

}  // namespace ocp_group::models
