#pragma once
// The PMP control law (45)-(46), (51)-(54): the bang value on the side of σ, the special value inside
// the band |σ| < ε₀. A mode per control component records the choice: −1 (lower bound), 0 (special),
// +1 (upper bound); the integrators choose modes from σ and hold them between switches.
#include <vector>

namespace ocp_group {

inline int control_mode(double sigma, double epsilon0) {
  if (sigma >= epsilon0) return 1;
  if (sigma <= -epsilon0) return -1;
  return 0;
}

// The control values that modes stand for.
inline void controls_from_modes(const std::vector<int>& modes, const std::vector<double>& lower,
                                const std::vector<double>& upper, const std::vector<double>& special,
                                std::vector<double>& u) {
  for (std::size_t i = 0; i < modes.size(); ++i)
    u[i] = modes[i] > 0 ? upper[i] : (modes[i] < 0 ? lower[i] : special[i]);
}

}  // namespace ocp_group
