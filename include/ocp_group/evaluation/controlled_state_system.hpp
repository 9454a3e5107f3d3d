#pragma once
// The states of a group (and the two penalty integrals) driven by a control signal u(t): the
// direct method's system, and the verification's replay of any method's controls.
#include <span>
#include <vector>

#include "ocp_group/evaluation/hybrid_system.hpp"
#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

// u(t) for the whole group, with the times where it has a jump or kink.
class ControlSignal {
 public:
  virtual ~ControlSignal() = default;
  virtual void at(double t, double* u) const = 0;
  virtual std::span<const double> breakpoints() const = 0;
};

// The recorded controls of a trajectory, each held until the next sample (zero-order hold).
class HeldControl final : public ControlSignal {
 public:
  HeldControl(std::vector<double> times, std::vector<std::vector<double>> values);
  void at(double t, double* u) const override;
  std::span<const double> breakpoints() const override { return breakpoints_; }

 private:
  std::vector<double> times_;
  std::vector<std::vector<double>> values_;
  std::vector<double> breakpoints_;
};

// A continuous control given by samples, linear between them: the replay of a smooth control law
// (the smoothed extremal's), for which holding each sample would add an O(Δt) error.
class InterpolatedControl final : public ControlSignal {
 public:
  InterpolatedControl(std::vector<double> times, std::vector<std::vector<double>> values);
  void at(double t, double* u) const override;
  std::span<const double> breakpoints() const override { return {}; }

 private:
  std::vector<double> times_;
  std::vector<std::vector<double>> values_;
};

// z = [x (n), ∫Σμ²(φ), ∫Σμ²(χ)].
class ControlledStateSystem final : public HybridSystem {
 public:
  // early_stop = false: the integration runs to its end time whatever Σδ does (stop_function > 0).
  ControlledStateSystem(const Problem& problem, const ControlSignal& control, bool early_stop = true);

  int size() const override { return n_ + 2; }
  void rhs(double t, const double* z, double* dz) override;
  void set_modes_from_state(double, const double*) override {}
  int switch_root_count() const override { return 0; }
  void switch_roots(double, const double*, double*) override {}
  void on_switch(double, const double*, const int*) override {}
  double stop_function(const double* z) const override;
  std::span<const double> breakpoints() const override { return control_.breakpoints(); }
  void record(double t, const double* z, std::vector<double>& row) override;

 private:
  const Problem& problem_;
  const ControlSignal& control_;
  int n_;
  std::vector<double> u_;
  bool early_stop_ = true;
};

}  // namespace ocp_group
