#pragma once
// ModelAdapter<M>: a RobotModel built from a model struct M. M provides
//   static constexpr const char* kName; static constexpr int kStateSize, kControlSize;
//   static constexpr int kPositionX, kPositionY; static constexpr bool kControlAffine;
//   static constexpr double kSwitchingGain;
//   static std::vector<std::string> state_names(), control_names();
//   template <class S> static void dynamics(const Eigen::Matrix<S, kStateSize, 1>& x,
//                                           const Eigen::Matrix<S, kControlSize, 1>& u,
//                                           Eigen::Matrix<S, kStateSize, 1>& dx);
// and optionally the closed forms
//   static void state_costate(const double* x, const double* u, const double* psi, double* dx, double* dpsi);
//   static void switching(const double* x, const double* psi, double* sigma);
// and the geometric guess's state (RobotModel::path_state)
//   static void path_state(const double* start, double px, double py, double vx, double vy, double* x);
// Jacobians come from Eigen's forward-mode AutoDiffScalar applied to the templated dynamics; second
// derivatives from the same scalar nested in itself.
#include "ocp_group/models/robot_model.hpp"  // brings Eigen/Dense, which AutoDiff needs first

#include <unsupported/Eigen/AutoDiff>

namespace ocp_group {

template <class M>
concept HasClosedFormCostate = requires(const double* c, double* d) { M::state_costate(c, c, c, d, d); };
template <class M>
concept HasClosedFormSwitching = requires(const double* c, double* d) { M::switching(c, c, d); };

template <class M>
concept HasPathState = requires(const double* c, double v, double* d) { M::path_state(c, v, v, v, v, d); };

template <class M>
class ModelAdapter final : public RobotModel {
 public:
  static constexpr int N = M::kStateSize;
  static constexpr int C = M::kControlSize;
  using StateVec = Eigen::Matrix<double, N, 1>;
  using ControlVec = Eigen::Matrix<double, C, 1>;

  ModelAdapter() : state_names_(M::state_names()), control_names_(M::control_names()) {}

  std::string_view name() const override { return M::kName; }
  int state_size() const override { return N; }
  int control_size() const override { return C; }
  int position_x_index() const override { return M::kPositionX; }
  int position_y_index() const override { return M::kPositionY; }
  const std::vector<std::string>& state_names() const override { return state_names_; }
  const std::vector<std::string>& control_names() const override { return control_names_; }
  bool control_affine() const override { return M::kControlAffine; }

  void dynamics(const double* x, const double* u, double* dx) const override {
    StateVec out;
    M::dynamics(StateVec(Eigen::Map<const StateVec>(x)), ControlVec(Eigen::Map<const ControlVec>(u)), out);
    Eigen::Map<StateVec>{dx} = out;
  }

  // Both in one pass of the dynamics (one sin/cos where two passes took two).
  void jacobians(const double* x, const double* u, Eigen::MatrixXd& A, Eigen::MatrixXd& B) const override {
    constexpr int K = N + C;
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, K, 1>>;
    Eigen::Matrix<AD, N, 1> xa, fa;
    Eigen::Matrix<AD, C, 1> ua;
    for (int i = 0; i < N; ++i) xa[i] = AD(x[i], K, i);
    for (int i = 0; i < C; ++i) ua[i] = AD(u[i], K, N + i);
    M::dynamics(xa, ua, fa);
    A.resize(N, N);
    B.resize(N, C);
    for (int r = 0; r < N; ++r) {
      A.row(r) = fa[r].derivatives().template head<N>().transpose();
      B.row(r) = fa[r].derivatives().template tail<C>().transpose();
    }
  }

  void state_costate(const double* x, const double* u, const double* psi, double* dx,
                     double* dpsi) const override {
    if constexpr (HasClosedFormCostate<M>) {
      M::state_costate(x, u, psi, dx, dpsi);
    } else {
      state_costate_autodiff(x, u, psi, dx, dpsi);
    }
  }

  void switching(const double* x, const double* psi, double* sigma) const override {
    if constexpr (HasClosedFormSwitching<M>) {
      M::switching(x, psi, sigma);
    } else {
      switching_autodiff(x, psi, sigma);
    }
  }

  void path_state(const double* start, double px, double py, double vx, double vy, double* x) const override {
    if constexpr (HasPathState<M>) {
      M::path_state(start, px, py, vx, vy, x);
    } else {
      RobotModel::path_state(start, px, py, vx, vy, x);
    }
  }

  void state_costate_autodiff(const double* x, const double* u, const double* psi, double* dx,
                              double* dpsi) const override {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
    Eigen::Matrix<AD, N, 1> xa;
    Eigen::Matrix<AD, C, 1> ua;
    for (int i = 0; i < N; ++i) xa[i] = AD(x[i], N, i);
    for (int i = 0; i < C; ++i) ua[i] = AD(u[i]);
    Eigen::Matrix<AD, N, 1> fa;
    M::dynamics(xa, ua, fa);
    Eigen::Map<StateVec> out_dpsi(dpsi);
    out_dpsi.setZero();
    for (int r = 0; r < N; ++r) {
      dx[r] = fa[r].value();
      out_dpsi -= psi[r] * fa[r].derivatives();
    }
  }

  void switching_autodiff(const double* x, const double* psi, double* sigma) const override {
    // Control-affine: ∂f/∂u does not depend on u, so evaluate it at u = 0.
    const ControlVec zero = ControlVec::Zero();
    const Eigen::Matrix<double, N, C> B = control_jacobian(x, zero.data());
    Eigen::Map<ControlVec>{sigma} = M::kSwitchingGain * B.transpose() * Eigen::Map<const StateVec>(psi);
  }

  void hamiltonian_second_order(const double* x, const double* u, const double* psi,
                                ModelSecondOrder& out) const override {
    constexpr int K = N + C;  // derivatives with respect to (x, u)
    using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, K, 1>>;
    using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, K, 1>>;
    const auto seed = [](double v, int i) {
      Outer s;
      s.value() = Inner(v, K, i);
      for (int k = 0; k < K; ++k) s.derivatives()[k] = Inner(k == i ? 1.0 : 0.0, Eigen::Matrix<double, K, 1>::Zero());
      return s;
    };
    Eigen::Matrix<Outer, N, 1> xa, fa;
    Eigen::Matrix<Outer, C, 1> ua;
    for (int i = 0; i < N; ++i) xa[i] = seed(x[i], i);
    for (int i = 0; i < C; ++i) ua[i] = seed(u[i], N + i);
    M::dynamics(xa, ua, fa);
    out.f.resize(N);
    out.A.resize(N, N);
    out.B.resize(N, C);
    out.h_xx.setZero(N, N);
    out.h_xu.setZero(N, C);
    for (int r = 0; r < N; ++r) {
      out.f[r] = fa[r].value().value();
      const Eigen::Matrix<double, K, 1>& grad = fa[r].value().derivatives();
      out.A.row(r) = grad.template head<N>().transpose();
      out.B.row(r) = grad.template tail<C>().transpose();
      for (int k = 0; k < N; ++k) {
        const Eigen::Matrix<double, K, 1>& hess_row = fa[r].derivatives()[k].derivatives();
        out.h_xx.row(k) += psi[r] * hess_row.template head<N>().transpose();
        out.h_xu.row(k) += psi[r] * hess_row.template tail<C>().transpose();
      }
    }
  }

 private:
  Eigen::Matrix<double, N, N> state_jacobian(const double* x, const double* u) const {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
    Eigen::Matrix<AD, N, 1> xa, fa;
    Eigen::Matrix<AD, C, 1> ua;
    for (int i = 0; i < N; ++i) xa[i] = AD(x[i], N, i);
    for (int i = 0; i < C; ++i) ua[i] = AD(u[i]);
    M::dynamics(xa, ua, fa);
    Eigen::Matrix<double, N, N> A;
    for (int r = 0; r < N; ++r) A.row(r) = fa[r].derivatives().transpose();
    return A;
  }
  Eigen::Matrix<double, N, C> control_jacobian(const double* x, const double* u) const {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, C, 1>>;
    Eigen::Matrix<AD, N, 1> xa, fa;
    Eigen::Matrix<AD, C, 1> ua;
    for (int i = 0; i < N; ++i) xa[i] = AD(x[i]);
    for (int i = 0; i < C; ++i) ua[i] = AD(u[i], C, i);
    M::dynamics(xa, ua, fa);
    Eigen::Matrix<double, N, C> B;
    for (int r = 0; r < N; ++r) B.row(r) = fa[r].derivatives().transpose();
    return B;
  }

  std::vector<std::string> state_names_;
  std::vector<std::string> control_names_;
};

}  // namespace ocp_group
