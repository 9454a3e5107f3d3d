#pragma once
// Planar point mass with an acceleration control per axis.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ocp_group::models {

struct DoubleIntegrator {
  static constexpr const char* kName = "double_integrator";
  static constexpr int kStateSize = 4;  // x, y, vx, vy
  static constexpr int kControlSize = 2;  // ax, ay
  static constexpr int kPositionX = 0;
  static constexpr int kPositionY = 1;
  static constexpr bool kControlAffine = true;
  static constexpr double kSwitchingGain = 1.0;
  static std::vector<std::string> state_names() { return {"x", "y", "vx", "vy"}; }
  static std::vector<std::string> control_names() { return {"ax", "ay"}; }

  static void path_state(const double*, double px, double py, double vx, double vy, double* x) {
    x[0] = px;
    x[1] = py;
    x[2] = vx;
    x[3] = vy;
  }

  template <class S>
  static void dynamics(const Eigen::Matrix<S, 4, 1>& x, const Eigen::Matrix<S, 2, 1>& u,
                       Eigen::Matrix<S, 4, 1>& dx) {
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = u[0];
    dx[3] = u[1];
  }
};

}  // namespace ocp_group::models
