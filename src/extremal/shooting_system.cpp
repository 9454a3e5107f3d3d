#include "ocp_group/extremal/shooting_system.hpp"

#include <stdexcept>

#include "ocp_group/evaluation/rk4_step.hpp"

namespace ocp_group {

MultipleShooting::MultipleShooting(const SmoothedHamiltonian& hamiltonian, int intervals, int substeps)
    : h_(&hamiltonian),
      n_(hamiltonian.state_size()),
      intervals_(intervals),
      substeps_(substeps),
      x0_(hamiltonian.group().initial_state()),
      xf_(hamiltonian.group().target_state()) {
  if (intervals < 1 || substeps < 1)
    throw std::invalid_argument("MultipleShooting: intervals and substeps must be at least 1");
}

Eigen::VectorXd MultipleShooting::pack(const std::vector<Eigen::VectorXd>& nodes, double final_time) const {
  if (static_cast<int>(nodes.size()) != intervals_) throw std::invalid_argument("MultipleShooting::pack: need M nodes");
  Eigen::VectorXd w(size());
  w.head(n_) = nodes[0].tail(n_);
  for (int k = 1; k < intervals_; ++k) w.segment(n_ + 2 * n_ * (k - 1), 2 * n_) = nodes[k];
  w[size() - 1] = final_time;
  return w;
}

std::vector<Eigen::VectorXd> MultipleShooting::unpack(const Eigen::VectorXd& w) const {
  std::vector<Eigen::VectorXd> nodes(intervals_, Eigen::VectorXd(2 * n_));
  nodes[0] << x0_, w.head(n_);
  for (int k = 1; k < intervals_; ++k) nodes[k] = w.segment(n_ + 2 * n_ * (k - 1), 2 * n_);
  return nodes;
}

void MultipleShooting::integrate_arc(Eigen::VectorXd& z, double final_time, ArcSamples* samples) const {
  const double h = 1.0 / (intervals_ * substeps_);
  const int d = 2 * n_;
  Rk4Buffers<Eigen::VectorXd> b(d);
  double obstacle[4], collision[4];
  if (samples) {
    samples->z.assign(1, z);
    samples->obstacle_integral = samples->collision_integral = 0.0;
  }
  for (int step = 0; step < substeps_; ++step) {
    rk4_step(
        [&](int stage, const double* zs, double* dz) {
          h_->flow(zs, dz);
          if (samples) h_->penalty_integrands(zs, &obstacle[stage], &collision[stage]);
        },
        z, b, 0.5 * h * final_time, h * final_time, h * final_time / 6.0);
    if (samples) {
      const double w = h * final_time / 6.0;
      samples->obstacle_integral += w * (obstacle[0] + 2.0 * obstacle[1] + 2.0 * obstacle[2] + obstacle[3]);
      samples->collision_integral += w * (collision[0] + 2.0 * collision[1] + 2.0 * collision[2] + collision[3]);
      samples->z.push_back(z);
    }
  }
}

void MultipleShooting::integrate_arc_sensitivity(Eigen::VectorXd& z, double final_time, Eigen::MatrixXd& Y) const {
  // RK4 applied to (z, Y) with dY/ds = t_f·DF(z)·Y + [0 | F(z)] is exactly the derivative of the RK4
  // map: the state-only step of rk4_step.hpp on the pair, stored as one vector [z, Y column by column].
  const double h = 1.0 / (intervals_ * substeps_);
  const int d = 2 * n_, cells = d * (d + 1);
  Eigen::VectorXd zy(d + cells);
  zy.head(d) = z;
  Eigen::Map<Eigen::MatrixXd>(zy.data() + d, d, d + 1).leftCols(d).setIdentity();
  Eigen::Map<Eigen::MatrixXd>(zy.data() + d, d, d + 1).col(d).setZero();
  Rk4Buffers<Eigen::VectorXd> b(d + cells);
  Eigen::VectorXd f(d);
  Eigen::MatrixXd jac(d, d);
  const auto flow = [&](int, const double* s, double* ds) {
    h_->flow_jacobian(s, f.data(), jac);
    Eigen::Map<Eigen::VectorXd>(ds, d) = final_time * f;
    Eigen::Map<Eigen::MatrixXd> K(ds + d, d, d + 1);
    K.noalias() = final_time * jac * Eigen::Map<const Eigen::MatrixXd>(s + d, d, d + 1);
    K.col(d) += f;
  };
  for (int step = 0; step < substeps_; ++step) rk4_step(flow, zy, b, 0.5 * h, h, h / 6.0);
  z = zy.head(d);
  Y = Eigen::Map<const Eigen::MatrixXd>(zy.data() + d, d, d + 1);
}

void MultipleShooting::residual(const Eigen::VectorXd& w, Eigen::VectorXd& r) const {
  const std::vector<Eigen::VectorXd> nodes = unpack(w);
  const double tf = final_time(w);
  r.resize(size());
  for (int k = 0; k < intervals_; ++k) {
    Eigen::VectorXd z = nodes[k];
    integrate_arc(z, tf, nullptr);
    const int row = 2 * n_ * k;
    if (k + 1 < intervals_) {
      r.segment(row, 2 * n_) = z - nodes[k + 1];
    } else {
      r.segment(row, n_) = z.head(n_) - xf_;
      r[row + n_] = h_->value(z.data());
    }
  }
}

void MultipleShooting::residual_jacobian(const Eigen::VectorXd& w, Eigen::VectorXd& r,
                                         Eigen::SparseMatrix<double>& jac) const {
  const std::vector<Eigen::VectorXd> nodes = unpack(w);
  const double tf = final_time(w);
  const int d = 2 * n_, tf_col = size() - 1;
  r.resize(size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(intervals_) * d * (2 * d + 2));
  Eigen::MatrixXd Y;
  Eigen::VectorXd grad(d);
  for (int k = 0; k < intervals_; ++k) {
    Eigen::VectorXd z = nodes[k];
    integrate_arc_sensitivity(z, tf, Y);
    const int row = d * k;
    // Columns of this arc's start: ψ(0) for the first arc (x_0 is fixed), all of z_k after it.
    const int first_in = k == 0 ? n_ : 0;
    const int col0 = k == 0 ? 0 : n_ + d * (k - 1);
    const auto put = [&](int rows, const Eigen::MatrixXd& block, int row_at) {
      for (int i = 0; i < rows; ++i) {
        for (int c = first_in; c < d; ++c) entries.emplace_back(row_at + i, col0 + c - first_in, block(i, c));
        entries.emplace_back(row_at + i, tf_col, block(i, d));
      }
    };
    if (k + 1 < intervals_) {
      r.segment(row, d) = z - nodes[k + 1];
      put(d, Y, row);
      for (int i = 0; i < d; ++i) entries.emplace_back(row + i, n_ + d * k + i, -1.0);
    } else {
      r.segment(row, n_) = z.head(n_) - xf_;
      r[row + n_] = h_->value(z.data());
      h_->gradient(z.data(), grad.data());
      Eigen::MatrixXd rows(n_ + 1, d + 1);
      rows.topRows(n_) = Y.topRows(n_);
      rows.row(n_) = grad.transpose() * Y;
      put(n_ + 1, rows, row);
    }
  }
  jac.resize(size(), size());
  jac.setFromTriplets(entries.begin(), entries.end());
}

}  // namespace ocp_group
