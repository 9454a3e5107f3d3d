#pragma once
// The classical fourth-order Runge–Kutta step of a state alone: the sample-and-hold RK4 of
// integrator.hpp and the arcs of the extremal's indirect shooting (extremal/shooting_system.hpp)
// take it. The search's lane kernels (src/evaluation/lanes/) have their own, SIMD, copy; the
// variational steps that carry a Jacobian with the state have theirs: the refinement's
// transcription one per-robot substep (robot_stage_state, robot_stage_derivative,
// robot_substep_end in transcription.cpp) that its interval propagation and its check-point probes
// share, its taped Hessian interval and the shooting arcs' sensitivity their own. The operations,
// and their order, are those both callers took before, so that their results stay bit-identical.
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
