#pragma once
// The run-time face of a robot model. Concrete models are small templated structs (see models/);
// ModelAdapter<M> (model_adapter.hpp) turns one into a RobotModel. A RobotModel is immutable, so any
// number of threads may share one.
#include <Eigen/Dense>
#include <string>
#include <string_view>
#include <vector>

namespace ocp_group {

// Second-order data of a model's share of the Hamiltonian, h(x, u) = ψᵀf(x, u), at one (x, u, ψ):
// f, A = ∂f/∂x, B = ∂f/∂u, h_xx = ∂²h/∂x², h_xu = ∂²h/∂x∂u. The smoothed extremal's Jacobian needs them.
struct ModelSecondOrder {
  Eigen::VectorXd f;
  Eigen::MatrixXd A, B, h_xx, h_xu;
};

class RobotModel {
 public:
  virtual ~RobotModel() = default;

  virtual std::string_view name() const = 0;
  virtual int state_size() const = 0;
  virtual int control_size() const = 0;
  // Indices of the planar position (x, y) inside the state: phase constraints act on it.
  virtual int position_x_index() const = 0;
  virtual int position_y_index() const = 0;
  virtual const std::vector<std::string>& state_names() const = 0;
  virtual const std::vector<std::string>& control_names() const = 0;
  // The PMP control law (bang-bang with special modes) maximises H only for control-affine models.
  virtual bool control_affine() const = 0;

  // dx = f(x, u).
  virtual void dynamics(const double* x, const double* u, double* dx) const = 0;
  // A = ∂f/∂x, B = ∂f/∂u by automatic differentiation.
  virtual void jacobians(const double* x, const double* u, Eigen::MatrixXd& A, Eigen::MatrixXd& B) const = 0;
  // dx = f(x, u) and dpsi = -(∂f/∂x)ᵀ psi: the model's share of the costate equation. Uses the
  // model's closed form where it has one, automatic differentiation otherwise.
  virtual void state_costate(const double* x, const double* u, const double* psi, double* dx,
                             double* dpsi) const = 0;
  // sigma = g · (∂f/∂u)ᵀ psi, the switching functions (g = switching_gain, see the models).
  virtual void switching(const double* x, const double* psi, double* sigma) const = 0;
  // The same two by automatic differentiation only, so tests can compare the closed forms.
  virtual void state_costate_autodiff(const double* x, const double* u, const double* psi, double* dx,
                                      double* dpsi) const = 0;
  virtual void switching_autodiff(const double* x, const double* psi, double* sigma) const = 0;
  // ModelSecondOrder at (x, u, ψ) by nested automatic differentiation.
  virtual void hamiltonian_second_order(const double* x, const double* u, const double* psi,
                                        ModelSecondOrder& out) const = 0;

  // A state at position (px, py) moving with planar velocity (vx, vy), as close to `previous` (the
  // path's state one sample before) as the model allows: how a geometric guess (a path, no
  // controls) becomes states the dynamics can follow. A heading points along ±v, whichever is
  // nearer the previous one's; velocity states take v. The default keeps every other state of
  // `previous`. (The guess then eases the ends in: refinement/path_trajectory.hpp.)
  virtual void path_state(const double* previous, double px, double py, double vx, double vy, double* x) const {
    for (int i = 0; i < state_size(); ++i) x[i] = previous[i];
    x[position_x_index()] = px;
    x[position_y_index()] = py;
    (void)vx;
    (void)vy;
  }
};

}  // namespace ocp_group
