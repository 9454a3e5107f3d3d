#include "ocp_group/evaluation/controlled_state_system.hpp"

#include <algorithm>

namespace ocp_group {

HeldControl::HeldControl(std::vector<double> times, std::vector<std::vector<double>> values)
    : times_(std::move(times)), values_(std::move(values)) {
  for (std::size_t k = 1; k < times_.size(); ++k)
    if (values_[k] != values_[k - 1]) breakpoints_.push_back(times_[k]);
}

void HeldControl::at(double t, double* u) const {
  std::size_t k = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin();
  k = k == 0 ? 0 : k - 1;
  std::copy(values_[k].begin(), values_[k].end(), u);
}

InterpolatedControl::InterpolatedControl(std::vector<double> times, std::vector<std::vector<double>> values)
    : times_(std::move(times)), values_(std::move(values)) {}

void InterpolatedControl::at(double t, double* u) const {
  const std::size_t k = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin();
  if (k == 0 || k == times_.size()) {
    const auto& v = values_[k == 0 ? 0 : times_.size() - 1];
    std::copy(v.begin(), v.end(), u);
    return;
  }
  const double w = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
  for (std::size_t i = 0; i < values_[k].size(); ++i) u[i] = values_[k - 1][i] + w * (values_[k][i] - values_[k - 1][i]);
}

ControlledStateSystem::ControlledStateSystem(const Problem& problem, const ControlSignal& control, bool early_stop)
    : problem_(problem), control_(control), n_(problem.group.state_size()), u_(problem.group.control_size()),
      early_stop_(early_stop) {}

void ControlledStateSystem::rhs(double t, const double* z, double* dz) {
  const Group& g = problem_.group;
  control_.at(t, u_.data());
  for (int j = 0; j < g.robot_count(); ++j)
    g.robot(j).model->dynamics(z + g.state_offset(j), u_.data() + g.control_offset(j), dz + g.state_offset(j));
  g.penalties(z, 0.0, 0.0, nullptr, dz + n_, dz + n_ + 1);
}

double ControlledStateSystem::stop_function(const double* z) const {
  if (!early_stop_) return 1.0;
  return problem_.group.terminal_error_sum(z) - problem_.cost.epsilon;
}

void ControlledStateSystem::record(double t, const double* z, std::vector<double>& row) {
  control_.at(t, u_.data());
  row.assign(z, z + n_);
  row.insert(row.begin(), t);
  row.insert(row.end(), u_.begin(), u_.end());
}

}  // namespace ocp_group
