#pragma once
// An ODE whose right-hand side switches between modes (the control law's bang, special and
// breakpoint pieces). The integrators (integrator.hpp) drive it: CVODE freezes the mode between
// root-found events, RK4 re-derives it from the state at the start of every step and holds it.
#include <span>
#include <vector>

namespace ocp_group {

class HybridSystem {
 public:
  virtual ~HybridSystem() = default;
  virtual int size() const = 0;
  // Right-hand side with the modes as they stand.
  virtual void rhs(double t, const double* z, double* dz) = 0;
  // Choose the modes from the state alone (start of integration, after a breakpoint, every RK4 step).
  virtual void set_modes_from_state(double t, const double* z) = 0;
  // Mode-switch root functions (their count is fixed for the system).
  virtual int switch_root_count() const = 0;
  virtual void switch_roots(double t, const double* z, double* g) = 0;
  // A switch root i was crossed in direction dir[i] ∈ {−1, 0, +1}: update the modes.
  virtual void on_switch(double t, const double* z, const int* dir) = 0;
  // Early-stop function Σδ − ε: integration ends when it falls below zero.
  virtual double stop_function(const double* z) const = 0;
  // Times where the right-hand side has a kink in t (the direct method's nodes), ascending.
  virtual std::span<const double> breakpoints() const = 0;
  // Writes one trajectory row for (t, z) with the current modes.
  virtual void record(double t, const double* z, std::vector<double>& row) = 0;
};

}  // namespace ocp_group
