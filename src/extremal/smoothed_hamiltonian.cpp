#include "ocp_group/extremal/smoothed_hamiltonian.hpp"

#include <cmath>
#include <stdexcept>

namespace ocp_group {

namespace {
// ln cosh s without overflow: |s| + ln(1 + e^{−2|s|}) − ln 2.
double log_cosh(double s) {
  const double a = std::abs(s);
  return a + std::log1p(std::exp(-2.0 * a)) - std::log(2.0);
}
}  // namespace

SmoothedHamiltonian::SmoothedHamiltonian(const Group& group, double a, double b, double epsilon)
    : group_(&group), a_(a), b_(b), epsilon_(epsilon), n_(group.state_size()), m_(group.control_size()) {
  if (!(epsilon > 0.0)) throw std::invalid_argument("SmoothedHamiltonian: epsilon must be positive");
  for (const Robot& r : group.robots())
    if (!r.model->control_affine())
      throw std::invalid_argument("SmoothedHamiltonian: model '" + std::string(r.model->name()) +
                                  "' is not control-affine");
  const Eigen::VectorXd lo = group.control_lower(), hi = group.control_upper();
  centre_ = 0.5 * (hi + lo);
  radius_ = 0.5 * (hi - lo);
  second_order_.resize(group.robot_count());
  state_jac_.resize(group.robot_count());
  control_jac_.resize(group.robot_count());
  u_.resize(m_);
  sigma_.resize(m_);
}

void SmoothedHamiltonian::control(const double* z, double* u, double* sigma) const {
  const Group& g = *group_;
  const double* psi = z + n_;
  for (int j = 0; j < g.robot_count(); ++j) {
    const int o = g.state_offset(j), c = g.control_offset(j);
    const RobotModel& model = *g.robot(j).model;
    // Control-affine: B does not depend on u.
    const Eigen::MatrixXd& B = control_jac_[j];
    model.jacobians(z + o, centre_.data() + c, state_jac_[j], control_jac_[j]);
    Eigen::Map<Eigen::VectorXd>(sigma + c, B.cols()) =
        B.transpose() * Eigen::Map<const Eigen::VectorXd>(psi + o, B.rows());
  }
  for (int i = 0; i < m_; ++i) u[i] = centre_[i] + radius_[i] * std::tanh(sigma[i] / epsilon_);
}

double SmoothedHamiltonian::value(const double* z) const {
  const Group& g = *group_;
  control(z, u_.data(), sigma_.data());
  double obstacle = 0.0, collision = 0.0;
  penalty_integrands(z, &obstacle, &collision);
  double h = -1.0 - obstacle - collision;
  Eigen::VectorXd f;
  for (int j = 0; j < g.robot_count(); ++j) {
    const int o = g.state_offset(j);
    const RobotModel& model = *g.robot(j).model;
    f.resize(model.state_size());
    model.dynamics(z + o, centre_.data() + g.control_offset(j), f.data());
    h += Eigen::Map<const Eigen::VectorXd>(z + n_ + o, f.size()).dot(f);
  }
  for (int i = 0; i < m_; ++i) h += epsilon_ * radius_[i] * log_cosh(sigma_[i] / epsilon_);
  return h;
}

void SmoothedHamiltonian::penalty_integrands(const double* x, double* obstacle, double* collision) const {
  double po = 0.0, pc = 0.0;
  group_->penalties(x, 0.0, 0.0, nullptr, &po, &pc);
  *obstacle = a_ * po;
  *collision = b_ * pc;
}

void SmoothedHamiltonian::flow(const double* z, double* dz) const {
  const Group& g = *group_;
  control(z, u_.data(), sigma_.data());
  for (int j = 0; j < g.robot_count(); ++j) {
    const int o = g.state_offset(j);
    g.robot(j).model->state_costate(z + o, u_.data() + g.control_offset(j), z + n_ + o, dz + o, dz + n_ + o);
  }
  g.penalties(z, a_, b_, dz + n_, nullptr, nullptr);
}

void SmoothedHamiltonian::gradient(const double* z, double* grad) const {
  Eigen::VectorXd dz(2 * n_);
  flow(z, dz.data());
  for (int i = 0; i < n_; ++i) {
    grad[i] = -dz[n_ + i];
    grad[n_ + i] = dz[i];
  }
}

void SmoothedHamiltonian::flow_jacobian(const double* z, double* dz, Eigen::MatrixXd& jacobian) const {
  const Group& g = *group_;
  const int n = n_;
  control(z, u_.data(), sigma_.data());
  jacobian.setZero(2 * n, 2 * n);
  for (int j = 0; j < g.robot_count(); ++j) {
    const int o = g.state_offset(j), c = g.control_offset(j);
    const RobotModel& model = *g.robot(j).model;
    const int nj = model.state_size(), mj = model.control_size();
    ModelSecondOrder& d = second_order_[j];
    model.hamiltonian_second_order(z + o, u_.data() + c, z + n + o, d);
    // ∂u/∂z = D ∂σ/∂z with D = r(1 − tanh²)/ε, ∂σ/∂x = h_xuᵀ, ∂σ/∂ψ = Bᵀ.
    gain_.resize(mj);
    for (int i = 0; i < mj; ++i) {
      const double t = std::tanh(sigma_[c + i] / epsilon_);
      gain_[i] = radius_[c + i] * (1.0 - t * t) / epsilon_;
    }
    control_gain_.noalias() = d.B * gain_.asDiagonal();
    costate_gain_.noalias() = d.h_xu * gain_.asDiagonal();
    const Eigen::Map<const Eigen::VectorXd> psi(z + n + o, nj);
    Eigen::Map<Eigen::VectorXd>(dz + o, nj) = d.f;
    Eigen::Map<Eigen::VectorXd>(dz + n + o, nj).noalias() = -d.A.transpose() * psi;
    jacobian.block(o, o, nj, nj) = d.A;
    jacobian.block(o, o, nj, nj).noalias() += control_gain_ * d.h_xu.transpose();
    jacobian.block(o, n + o, nj, nj).noalias() = control_gain_ * d.B.transpose();
    jacobian.block(n + o, o, nj, nj) = -d.h_xx;
    jacobian.block(n + o, o, nj, nj).noalias() -= costate_gain_ * d.h_xu.transpose();
    jacobian.block(n + o, n + o, nj, nj) = -d.A.transpose();
    jacobian.block(n + o, n + o, nj, nj).noalias() -= costate_gain_ * d.B.transpose();
  }
  g.penalties(z, a_, b_, dz + n, nullptr, nullptr);
  penalty_hessian_.setZero(n, n);
  penalty_hessian(z, penalty_hessian_);
  jacobian.block(n, 0, n, n) += penalty_hessian_;
}

void SmoothedHamiltonian::penalty_hessian(const double* x, Eigen::MatrixXd& hess) const {
  // T = aμ²(φ), φ = r² − ‖o − p‖²: ∇T = 4aμ(o − p), ∇²T = 8a(o − p)(o − p)ᵀ − 4aμI where μ > 0.
  // T = bμ²(χ), χ = d² − ‖Δ‖², Δ = p_j − p_k: ∇²T = ±(8bΔΔᵀ − 4bμI), + on the jj and kk blocks.
  const Group& g = *group_;
  const auto pos = [&](int j) {
    const Robot& r = g.robot(j);
    return std::pair{g.state_offset(j) + r.model->position_x_index(), g.state_offset(j) + r.model->position_y_index()};
  };
  const auto add = [&](int rows_of, int cols_of, const Eigen::Matrix2d& block) {
    const auto [rx, ry] = pos(rows_of);
    const auto [cx, cy] = pos(cols_of);
    hess(rx, cx) += block(0, 0);
    hess(rx, cy) += block(0, 1);
    hess(ry, cx) += block(1, 0);
    hess(ry, cy) += block(1, 1);
  };
  for (int j = 0; j < g.robot_count(); ++j) {
    const auto [ix, iy] = pos(j);
    for (const CircularObstacle& ob : g.obstacles()) {
      const Eigen::Vector2d e(ob.x - x[ix], ob.y - x[iy]);
      const double mu = ob.radius * ob.radius - e.squaredNorm();
      if (mu <= 0.0) continue;
      add(j, j, 8.0 * a_ * e * e.transpose() - 4.0 * a_ * mu * Eigen::Matrix2d::Identity());
    }
  }
  const double d2 = g.min_distance() * g.min_distance();
  for (const auto& [j, k] : g.pairs()) {
    const auto [jx, jy] = pos(j);
    const auto [kx, ky] = pos(k);
    const Eigen::Vector2d delta(x[jx] - x[kx], x[jy] - x[ky]);
    const double mu = d2 - delta.squaredNorm();
    if (mu <= 0.0) continue;
    const Eigen::Matrix2d block = 8.0 * b_ * delta * delta.transpose() - 4.0 * b_ * mu * Eigen::Matrix2d::Identity();
    add(j, j, block);
    add(k, k, block);
    add(j, k, -block);
    add(k, j, -block);
  }
}

}  // namespace ocp_group
