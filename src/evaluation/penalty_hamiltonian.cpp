#include "ocp_group/evaluation/penalty_hamiltonian.hpp"

#include <vector>

namespace ocp_group {

double PenaltyHamiltonian::value(const double* x, const double* psi, const double* u) const {
  const Group& g = *group_;
  double h = -1.0 - a_ * g.obstacle_penalty(x) - b_ * g.collision_penalty(x);
  double dx[16];
  for (int j = 0; j < g.robot_count(); ++j) {
    const RobotModel& m = *g.robot(j).model;
    std::vector<double> big;
    double* f = dx;
    if (m.state_size() > 16) {
      big.resize(m.state_size());
      f = big.data();
    }
    m.dynamics(x + g.state_offset(j), u + g.control_offset(j), f);
    for (int i = 0; i < m.state_size(); ++i) h += psi[g.state_offset(j) + i] * f[i];
  }
  return h;
}

void PenaltyHamiltonian::state_costate(const double* x, const double* psi, const double* u, double* dx,
                                       double* dpsi) const {
  state_costate_integrands(x, psi, u, dx, dpsi, nullptr, nullptr);
}

void PenaltyHamiltonian::state_costate_integrands(const double* x, const double* psi, const double* u, double* dx,
                                                  double* dpsi, double* obstacle_integrand,
                                                  double* collision_integrand) const {
  const Group& g = *group_;
  for (int j = 0; j < g.robot_count(); ++j) {
    const int o = g.state_offset(j);
    g.robot(j).model->state_costate(x + o, u + g.control_offset(j), psi + o, dx + o, dpsi + o);
  }
  g.penalties(x, a_, b_, dpsi, obstacle_integrand, collision_integrand);
}

void PenaltyHamiltonian::state_costate_autodiff(const double* x, const double* psi, const double* u,
                                                double* dx, double* dpsi) const {
  const Group& g = *group_;
  for (int j = 0; j < g.robot_count(); ++j) {
    const int o = g.state_offset(j);
    g.robot(j).model->state_costate_autodiff(x + o, u + g.control_offset(j), psi + o, dx + o, dpsi + o);
  }
  g.penalties(x, a_, b_, dpsi, nullptr, nullptr);
}

void PenaltyHamiltonian::switching(const double* x, const double* psi, double* sigma) const {
  const Group& g = *group_;
  for (int j = 0; j < g.robot_count(); ++j) {
    const int o = g.state_offset(j);
    g.robot(j).model->switching(x + o, psi + o, sigma + g.control_offset(j));
  }
}

}  // namespace ocp_group
