#pragma once
// The transcription's per-thread integration buffers, shared by transcription.cpp and
// transcription_hessian.cpp (not installed).
#include <Eigen/Dense>
#include <vector>

namespace ocp_group {

// Sensitivities of one robot's state with respect to its interval parameters
// p = [X_k^j (n_j), U_k^j (m_j), t_f]: an n_j × (n_j + m_j + 1) matrix.
struct RobotSensitivity {
  Eigen::VectorXd x;
  Eigen::MatrixXd D;
};

// One thread's stage buffers for propagate().
struct StageBuffers {
  std::vector<RobotSensitivity> cur, stage;
  std::vector<Eigen::VectorXd> k_prev, k_sum;
  std::vector<Eigen::MatrixXd> dk_prev, dk_sum;
  Eigen::MatrixXd A, B;
  Eigen::VectorXd group_state, penalty_grad;
  StageBuffers(int robots, int n)
      : cur(robots), stage(robots), k_prev(robots), k_sum(robots), dk_prev(robots), dk_sum(robots),
        group_state(Eigen::VectorXd::Zero(n)) {}
};

}  // namespace ocp_group
