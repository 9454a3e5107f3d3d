#pragma once
// A group of robots with their obstacles: the layout of the stacked state and control vectors,
// the robot pairs, and the phase-constraint penalties of SPEC §1–2.
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ocp_group/models/robot_model.hpp"

namespace ocp_group {

struct CircularObstacle {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

struct Robot {
  std::string name;
  std::shared_ptr<const RobotModel> model;
  Eigen::VectorXd initial;
  Eigen::VectorXd target;
  Eigen::VectorXd control_lower;
  Eigen::VectorXd control_upper;
};

class Group {
 public:
  Group() = default;
  Group(std::vector<Robot> robots, std::vector<CircularObstacle> obstacles, double min_distance);

  int robot_count() const { return static_cast<int>(robots_.size()); }
  int state_size() const { return state_size_; }      // n = Σ n_j
  int control_size() const { return control_size_; }  // m = Σ m_j
  const Robot& robot(int j) const { return robots_[j]; }
  const std::vector<Robot>& robots() const { return robots_; }
  int state_offset(int j) const { return state_offsets_[j]; }
  int control_offset(int j) const { return control_offsets_[j]; }
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }  // all j < k
  const std::vector<CircularObstacle>& obstacles() const { return obstacles_; }
  // The phase constraints at one instant, numbered robot j's obstacle o at j·O + o, then the pairs
  // in pairs()' order: what the hard rows, check points and dips of the refinement count.
  int constraint_count() const {
    return robot_count() * static_cast<int>(obstacles_.size()) + static_cast<int>(pairs_.size());
  }
  // What constraint c (0 … constraint_count() − 1) keeps apart: robot j from obstacle o (other −1)
  // or robots j and other (obstacle −1).
  struct PhaseConstraint {
    int robot = -1, other = -1, obstacle = -1;
    bool is_pair() const { return other >= 0; }
  };
  PhaseConstraint phase_constraint(int c) const {
    const int O = static_cast<int>(obstacles_.size()), RO = robot_count() * O;
    if (c < RO) return {c / O, -1, c % O};
    return {pairs_[c - RO].first, pairs_[c - RO].second, -1};
  }
  // The distance constraint c requires: its obstacle's radius, or d for a pair.
  double required_distance(int c) const {
    const PhaseConstraint pc = phase_constraint(c);
    return pc.is_pair() ? min_distance_ : obstacles_[pc.obstacle].radius;
  }
  double min_distance() const { return min_distance_; }
  // Where this group's (0, 0) lies in the coordinates the problem was given in (layout_shift.hpp):
  // descriptions add it, so that they speak the user's coordinates. Zero unless shifted.
  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  void set_origin(double x, double y) {
    origin_x_ = x;
    origin_y_ = y;
  }

  Eigen::VectorXd initial_state() const;
  Eigen::VectorXd target_state() const;
  Eigen::VectorXd control_lower() const;
  Eigen::VectorXd control_upper() const;

  // Σ_i Σ_j μ²(φ_i(x^j)) and Σ_{j<k} μ²(χ(x^j, x^k)) for the stacked state x.
  double obstacle_penalty(const double* x) const;
  double collision_penalty(const double* x) const;
  // One pass over robots, obstacles and pairs: grad += ∂/∂x [a·obstacle_penalty + b·collision_penalty]
  // and the two penalty sums themselves, each wherever its pointer is not null.
  // The terms of penalties() that involve robot j: its obstacle terms and its pairs with the robots
  // listed in `partners` (others, and j itself, are skipped), with their gradient.
  void robot_penalties(int j, const std::vector<int>& partners, const double* x, double a, double b, double* grad,
                       double* obstacle_sum, double* collision_sum) const;
  void penalties(const double* x, double a, double b, double* grad, double* obstacle_sum,
                 double* collision_sum) const;
  // δ_j = ‖x^j − x^{j,f}‖ for robot j, and Σ_j δ_j.
  double terminal_error(const double* x, int j) const;
  double terminal_error_sum(const double* x) const;
  // Distance from robot j to the nearest obstacle edge (negative inside) and to the nearest other robot.
  double obstacle_clearance(const double* x, int j) const;
  double nearest_robot_distance(const double* x, int j) const;

 private:
  double obstacle_term(const double* x, int j, const CircularObstacle& o, double a, double* grad) const;
  double pair_term(const double* x, int j, int k, double b, double* grad) const;
  double px(const double* x, int j) const { return x[state_offsets_[j] + pos_x_[j]]; }
  double py(const double* x, int j) const { return x[state_offsets_[j] + pos_y_[j]]; }

  std::vector<Robot> robots_;
  std::vector<CircularObstacle> obstacles_;
  double min_distance_ = 0.0;
  double origin_x_ = 0.0, origin_y_ = 0.0;
  int state_size_ = 0;
  int control_size_ = 0;
  std::vector<int> state_offsets_;
  std::vector<int> control_offsets_;
  std::vector<int> pos_x_;
  std::vector<int> pos_y_;
  std::vector<std::pair<int, int>> pairs_;
};

}  // namespace ocp_group
