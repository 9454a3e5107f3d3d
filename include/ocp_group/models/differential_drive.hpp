#pragma once
// The paper's differential-drive robot, eq. (33): wheel controls (u1, u2).
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "ocp_group/models/path_heading.hpp"

namespace ocp_group::models {

struct DifferentialDrive {
  static constexpr const char* kName = "differential_drive";
  static constexpr int kStateSize = 3;  // x, y, theta
  static constexpr int kControlSize = 2;
  static constexpr int kPositionX = 0;
  static constexpr int kPositionY = 1;
  static constexpr bool kControlAffine = true;
  // (45)-(46) switch on W ± psi_theta, which is 2·∂H/∂u for this model.
  static constexpr double kSwitchingGain = 2.0;
  static std::vector<std::string> state_names() { return {"x", "y", "theta"}; }
  static std::vector<std::string> control_names() { return {"u1", "u2"}; }

  template <class S>
  static void dynamics(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u,
                       Eigen::Matrix<S, 3, 1>& dx) {
    using std::cos;
    using std::sin;
    const S v = 0.5 * (u[0] + u[1]);
    dx[0] = v * cos(x[2]);
    dx[1] = v * sin(x[2]);
    dx[2] = 0.5 * (u[0] - u[1]);
  }

  static void path_state(const double* start, double px, double py, double vx, double vy, double* x) {
    x[0] = px;
    x[1] = py;
    x[2] = heading_along(start[2], vx, vy);
  }

  // SPEC §3 closed form of the model's share of ψ̇ (the penalty share is added by the Hamiltonian).
  static void state_costate(const double* x, const double* u, const double* psi, double* dx, double* dpsi) {
    const double c = std::cos(x[2]);
    const double s = std::sin(x[2]);
    const double v = 0.5 * (u[0] + u[1]);
    dx[0] = v * c;
    dx[1] = v * s;
    dx[2] = 0.5 * (u[0] - u[1]);
    dpsi[0] = 0.0;
    dpsi[1] = 0.0;
    dpsi[2] = v * (psi[0] * s - psi[1] * c);
  }

  // sigma1 = W + psi_theta, sigma2 = W - psi_theta, W = psi_x cos(theta) + psi_y sin(theta).
  static void switching(const double* x, const double* psi, double* sigma) {
    const double w = psi[0] * std::cos(x[2]) + psi[1] * std::sin(x[2]);
    sigma[0] = w + psi[2];
    sigma[1] = w - psi[2];
  }
};

}  // namespace ocp_group::models
