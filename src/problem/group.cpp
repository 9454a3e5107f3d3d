#include "ocp_group/problem/group.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ocp_group {

Group::Group(std::vector<Robot> robots, std::vector<CircularObstacle> obstacles, double min_distance)
    : robots_(std::move(robots)), obstacles_(std::move(obstacles)), min_distance_(min_distance) {
  for (const Robot& r : robots_) {
    if (!r.model) throw std::invalid_argument("Group: robot '" + r.name + "' has no model");
    state_offsets_.push_back(state_size_);
    control_offsets_.push_back(control_size_);
    state_size_ += r.model->state_size();
    control_size_ += r.model->control_size();
    pos_x_.push_back(r.model->position_x_index());
    pos_y_.push_back(r.model->position_y_index());
  }
  for (int j = 0; j < robot_count(); ++j)
    for (int k = j + 1; k < robot_count(); ++k) pairs_.emplace_back(j, k);
}

namespace {
template <class Get>
Eigen::VectorXd stack(const std::vector<Robot>& robots, int size, Get get) {
  Eigen::VectorXd out(size);
  int at = 0;
  for (const Robot& r : robots) {
    const Eigen::VectorXd& v = get(r);
    out.segment(at, v.size()) = v;
    at += static_cast<int>(v.size());
  }
  return out;
}
inline double mu(double a) { return a > 0.0 ? a : 0.0; }
}  // namespace

Eigen::VectorXd Group::initial_state() const {
  return stack(robots_, state_size_, [](const Robot& r) -> const Eigen::VectorXd& { return r.initial; });
}
Eigen::VectorXd Group::target_state() const {
  return stack(robots_, state_size_, [](const Robot& r) -> const Eigen::VectorXd& { return r.target; });
}
Eigen::VectorXd Group::control_lower() const {
  return stack(robots_, control_size_, [](const Robot& r) -> const Eigen::VectorXd& { return r.control_lower; });
}
Eigen::VectorXd Group::control_upper() const {
  return stack(robots_, control_size_, [](const Robot& r) -> const Eigen::VectorXd& { return r.control_upper; });
}

// Both sums come from the one loop in penalties(), so the three can never disagree.
double Group::obstacle_penalty(const double* x) const {
  double sum = 0.0;
  penalties(x, 0.0, 0.0, nullptr, &sum, nullptr);
  return sum;
}

double Group::collision_penalty(const double* x) const {
  double sum = 0.0;
  penalties(x, 0.0, 0.0, nullptr, nullptr, &sum);
  return sum;
}

// One obstacle term μ²(φ) of robot j and one pair term μ²(χ) of robots j, k, with their gradients
// (scaled by a and b) added to grad when it is not null: the one place these formulas live.
// φ = r² − (x*−x)² − (y*−y)² gives ∂φ/∂x = 2(x*−x), so ∂(aμ²(φ))/∂x = 4aμ(φ)(x*−x);
// χ = d² − ‖p^j − p^k‖² gives ∂χ/∂x^j = −2(x^j − x^k) and the opposite for robot k.
double Group::obstacle_term(const double* x, int j, const CircularObstacle& o, double a, double* grad) const {
  const double xj = px(x, j), yj = py(x, j);
  const double m = mu(o.radius * o.radius - (o.x - xj) * (o.x - xj) - (o.y - yj) * (o.y - yj));
  if (m == 0.0) return 0.0;
  if (grad) {
    grad[state_offsets_[j] + pos_x_[j]] += 4.0 * a * m * (o.x - xj);
    grad[state_offsets_[j] + pos_y_[j]] += 4.0 * a * m * (o.y - yj);
  }
  return m * m;
}

double Group::pair_term(const double* x, int j, int k, double b, double* grad) const {
  const double dx = px(x, j) - px(x, k), dy = py(x, j) - py(x, k);
  const double m = mu(min_distance_ * min_distance_ - dx * dx - dy * dy);
  if (m == 0.0) return 0.0;
  if (grad) {
    grad[state_offsets_[j] + pos_x_[j]] -= 4.0 * b * m * dx;
    grad[state_offsets_[j] + pos_y_[j]] -= 4.0 * b * m * dy;
    grad[state_offsets_[k] + pos_x_[k]] += 4.0 * b * m * dx;
    grad[state_offsets_[k] + pos_y_[k]] += 4.0 * b * m * dy;
  }
  return m * m;
}

void Group::penalties(const double* x, double a, double b, double* grad, double* obstacle_sum,
                      double* collision_sum) const {
  double obstacles = 0.0, collisions = 0.0;
  for (int j = 0; j < robot_count(); ++j)
    for (const CircularObstacle& o : obstacles_) obstacles += obstacle_term(x, j, o, a, grad);
  for (const auto& [j, k] : pairs_) collisions += pair_term(x, j, k, b, grad);
  if (obstacle_sum) *obstacle_sum = obstacles;
  if (collision_sum) *collision_sum = collisions;
}

void Group::robot_penalties(int j, const std::vector<int>& partners, const double* x, double a, double b,
                            double* grad, double* obstacle_sum, double* collision_sum) const {
  double obstacles = 0.0, collisions = 0.0;
  for (const CircularObstacle& o : obstacles_) obstacles += obstacle_term(x, j, o, a, grad);
  for (int k : partners)
    if (k != j) collisions += j < k ? pair_term(x, j, k, b, grad) : pair_term(x, k, j, b, grad);
  if (obstacle_sum) *obstacle_sum = obstacles;
  if (collision_sum) *collision_sum = collisions;
}

double Group::terminal_error(const double* x, int j) const {
  const Robot& r = robots_[j];
  const int n = static_cast<int>(r.target.size());
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = x[state_offsets_[j] + i] - r.target[i];
    s += e * e;
  }
  return std::sqrt(s);
}

double Group::terminal_error_sum(const double* x) const {
  double s = 0.0;
  for (int j = 0; j < robot_count(); ++j) s += terminal_error(x, j);
  return s;
}

double Group::obstacle_clearance(const double* x, int j) const {
  double best = std::numeric_limits<double>::infinity();
  for (const CircularObstacle& o : obstacles_)
    best = std::min(best, std::hypot(px(x, j) - o.x, py(x, j) - o.y) - o.radius);
  return best;
}

double Group::nearest_robot_distance(const double* x, int j) const {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < robot_count(); ++k)
    if (k != j) best = std::min(best, std::hypot(px(x, j) - px(x, k), py(x, j) - py(x, k)));
  return best;
}

}  // namespace ocp_group
