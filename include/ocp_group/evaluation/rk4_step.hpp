#pragma once
// The classical fourth-order Runge–Kutta step of one vector: the sample-and-hold RK4 of
// integrator.hpp, and both kinds of arc of the extremal's indirect shooting
// (extremal/shooting_system.hpp): the state-costate arc, and its sensitivity arc, which steps the
// pair (z, ∂z/∂[z₀, t_f]) as one vector. Three steppers stay apart, each for a reason:
// - the search's lane kernels (src/evaluation/lanes/): SIMD across individuals;
// - the transcription's per-robot variational substep (robot_stage_state, robot_stage_derivative,
//   robot_substep_end in transcription.cpp), shared by its interval propagation and its
//   check-point probes: it carries each robot's Jacobian blocks, not a dense one;
// - the taped forward sweep of the Hessian (transcription_hessian.cpp): it records every stage for
//   the discrete adjoint that follows, and replays the robots a column leaves unmoved.
// The operations, and their order, are those the callers took before, so their results stay
// bit-identical.
namespace ocp_group {

// The stage derivatives and the stage state of one step, sized once and reused.
template <class Vec>
struct Rk4Buffers {
  Vec k1, k2, k3, k4, tmp;
  explicit Rk4Buffers(int n) : k1(n), k2(n), k3(n), k4(n), tmp(n) {}
};

// One step of z' = f(z): the stages at z, z + half·k1, z + half·k2, z + full·k3, then
// z ← z + sixth·(k1 + 2·k2 + 2·k3 + k4), element by element. `half`, `full` and `sixth` are the
// caller's (h/2, h, h/6 of its step h, each rounded as the caller computes it). `f(stage, zs, k)`
// (stage 0 to 3) writes the derivative at zs into k; after the step `b.tmp` holds the last stage's state.
template <class Vec, class F>
void rk4_step(F&& f, Vec& z, Rk4Buffers<Vec>& b, double half, double full, double sixth) {
  const auto n = z.size();
  f(0, z.data(), b.k1.data());
  for (decltype(z.size()) i = 0; i < n; ++i) b.tmp[i] = z[i] + half * b.k1[i];
  f(1, b.tmp.data(), b.k2.data());
  for (decltype(z.size()) i = 0; i < n; ++i) b.tmp[i] = z[i] + half * b.k2[i];
  f(2, b.tmp.data(), b.k3.data());
  for (decltype(z.size()) i = 0; i < n; ++i) b.tmp[i] = z[i] + full * b.k3[i];
  f(3, b.tmp.data(), b.k4.data());
  for (decltype(z.size()) i = 0; i < n; ++i) z[i] += sixth * (b.k1[i] + 2.0 * b.k2[i] + 2.0 * b.k3[i] + b.k4[i]);
}

}  // namespace ocp_group
