#pragma once
// The PMP control law (45)-(46), (51)-(54) for a block of control components: the bang value on
// the side of σ, the special value inside the band |σ| < ε₀. Modes are −1 (lower bound), 0 (special),
// +1 (upper bound). The law either derives the modes from σ or applies modes frozen by the caller.
namespace ocp_group {

inline int control_mode(double sigma, double epsilon0) {
  if (sigma >= epsilon0) return 1;
  if (sigma <= -epsilon0) return -1;
  return 0;
}

struct ControlLaw {
  const double* lower = nullptr;
  const double* upper = nullptr;
  const double* special = nullptr;
  int* modes = nullptr;
  double epsilon0 = 0.0;
  bool modes_from_sigma = false;

  // The same law for the components starting at `offset`.
  ControlLaw shifted(int offset) const {
    return {lower + offset, upper + offset, special + offset, modes + offset, epsilon0, modes_from_sigma};
  }
  void apply(const double* sigma, double* u, int count) const {
    for (int i = 0; i < count; ++i) {
      if (modes_from_sigma) modes[i] = control_mode(sigma[i], epsilon0);
      u[i] = modes[i] > 0 ? upper[i] : (modes[i] < 0 ? lower[i] : special[i]);
    }
  }
};

}  // namespace ocp_group
