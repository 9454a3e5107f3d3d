// The RK4 shooting kernel over W search vectors at once, one per SIMD lane. Included by
// lanes_<isa>.cpp with OCP_LANE_NS (the namespace of that instruction set) and OCP_LANES defined.
//
// It reproduces integrate_rk4 (src/integrator.cpp) on the IndirectSystem / ControlledStateSystem
// right-hand sides operation by operation: sample and hold of the PMP modes at the step start, the
// early stop on the step grid, the penalty integrals as two extra states. Branches become masks; a
// lane whose vector has finished is refilled with the next one before the next step, so lanes never
// wait for each other. Every lane runs the same instructions, so a vector's result does not depend
// on its lane, its batch or its neighbours.
#include <immintrin.h>  // only intrinsics: always inlined, nothing the linker could merge

#include "lane_kernels.hpp"

namespace ocp_group::models {
struct DifferentialDrive;
struct Unicycle;
}  // namespace ocp_group::models

namespace ocp_group::lanes::OCP_LANE_NS {

#include "lane_math.inc"

// What the kernel needs of a heading model: (v, ω) from the controls, and the switching functions
// σ = g (∂f/∂u)ᵀ ψ, both as in the model struct (include/ocp_group/models/).
template <class Model>
struct HeadingLanes;

template <>
struct HeadingLanes<models::DifferentialDrive> {
  OCP_INLINE static void rates(V u0, V u1, V& v, V& w) {
    v = 0.5 * (u0 + u1);
    w = 0.5 * (u0 - u1);
  }
  OCP_INLINE static void switching(V c, V s, V px, V py, V pt, V& s0, V& s1) {
    const V w = px * c + py * s;
    s0 = w + pt;
    s1 = w - pt;
  }
};

template <>
struct HeadingLanes<models::Unicycle> {
  OCP_INLINE static void rates(V u0, V u1, V& v, V& w) {
    v = u0;
    w = u1;
  }
  OCP_INLINE static void switching(V c, V s, V px, V py, V pt, V& s0, V& s1) {
    s0 = px * c + py * s;
    s1 = pt;
  }
};

// Lane storage carved from the caller's workspace (aligned to 64 bytes).
struct Carver {
  double* at;
  V* take(int count) {
    V* p = reinterpret_cast<V*>(at);
    at += static_cast<long>(count) * W;
    return p;
  }
};

// Lane storage: an array inside the object when its size is known at compile time (so that the
// compiler can keep it in registers), else carved from the workspace.
template <int N>
struct Store {
  V at[N];
  V* data(Carver&, int) { return at; }
};
template <>
struct Store<0> {
  V* data(Carver& c, int count) { return c.take(count); }
};

OCP_INLINE int state_size(const LaneProblem& p) { return p.scheme == Scheme::kPmp ? 2 * p.n + 2 : p.n + 2; }

// Doubles of workspace one call needs (without the alignment slack).
OCP_INLINE long work_doubles(const LaneProblem& p) {
  const int zs = state_size(p);
  return static_cast<long>(W) * (7 * zs + 8 * p.robots + 4 * p.m + 8) + p.n + 2 + 2 * W;
}

// Which penalty terms can be non-zero anywhere in a step, in any lane: a stage point lies within
// √2·h·|v|max of the step's start, so a robot farther than r + 1.5·h·|v|max from an obstacle (or two
// robots farther than d + both margins apart) contribute exact zeros, which the step skips. The
// result is bit-identical to computing them.
constexpr int kMaxLiveObstacles = 32;
struct Liveness {
  bool all = true;
  unsigned obstacle[kMaxLiveObstacles];  // bit j: robot j may be inside obstacle o
  unsigned pair[16] = {};                // bit i of pair[j]: robots j < i may be too close
};

template <int R>
OCP_INLINE void find_live_terms(const LaneProblem& p, const V* z, V h, Liveness& live) {
  live.all = !(R > 0 && R <= 16 && p.obstacles <= kMaxLiveObstacles);
  if (live.all) return;
  constexpr int robots = R > 0 ? R : 1;
  V margin[robots];
  for (int j = 0; j < robots; ++j) margin[j] = 1.5 * h * p.max_speed[j] + 1e-9;
  for (int o = 0; o < p.obstacles; ++o) {
    const double* ob = p.obstacle + 3 * o;
    unsigned bits = 0;
    for (int j = 0; j < robots; ++j) {
      const V dx = ob[0] - z[3 * j], dy = ob[1] - z[3 * j + 1];
      const V reach = ob[2] + margin[j];
      if (any(dx * dx + dy * dy <= reach * reach)) bits |= 1u << j;
    }
    live.obstacle[o] = bits;
  }
  for (int j = 0; j < robots; ++j) {
    unsigned bits = 0;
    for (int i = j + 1; i < robots; ++i) {
      const V dx = z[3 * j] - z[3 * i], dy = z[3 * j + 1] - z[3 * i + 1];
      const V reach = p.min_distance + margin[j] + margin[i];
      if (any(dx * dx + dy * dy <= reach * reach)) bits |= 1u << i;
    }
    live.pair[j] = bits;
  }
}

// Σ_j μ²(φ) and Σ μ²(χ) at the stage positions, and (PMP) their gradient added to the costate rates,
// in the order of Group::penalties.
template <bool kGradient, int R>
OCP_INLINE void penalties(const LaneProblem& p, const Liveness& live, const V* zs, V* k, int psi, V& obstacle_sum,
                          V& collision_sum) {
  const int robots = R > 0 ? R : p.robots;
  const V zero{};
  V obstacles{}, collisions{};
  const double four_a = 4.0 * p.a, four_b = 4.0 * p.b;
  // Obstacles outer, robots inner: with the group size fixed at compile time the inner loop unrolls
  // and every state index is a constant (the states stay in registers).
  for (int o = 0; o < p.obstacles; ++o) {
    const double* ob = p.obstacle + 3 * o;
    const unsigned live_robots = live.all ? ~0u : live.obstacle[o];
    if (live_robots == 0) continue;
    for (int j = 0; j < robots; ++j) {
      if (!(live_robots >> j & 1u)) continue;
      const V dx = ob[0] - zs[3 * j], dy = ob[1] - zs[3 * j + 1];
      const V phi = ob[2] * ob[2] - dx * dx - dy * dy;
      const V mu = select(phi > 0.0, phi, zero);
      obstacles += mu * mu;
      if constexpr (kGradient) {
        k[psi + 3 * j] += four_a * mu * dx;
        k[psi + 3 * j + 1] += four_a * mu * dy;
      }
    }
  }
  const double d2 = p.min_distance * p.min_distance;
  for (int j = 0; j < robots; ++j) {
    const unsigned live_partners = live.all ? ~0u : live.pair[j];
    if (live_partners == 0) continue;
    for (int i = j + 1; i < robots; ++i) {  // the M(M−1)/2 pairs, each once
      if (!(live_partners >> i & 1u)) continue;
      const V dx = zs[3 * j] - zs[3 * i], dy = zs[3 * j + 1] - zs[3 * i + 1];
      const V chi = d2 - dx * dx - dy * dy;
      const V mu = select(chi > 0.0, chi, zero);
      collisions += mu * mu;
      if constexpr (kGradient) {
        k[psi + 3 * j] -= four_b * mu * dx;
        k[psi + 3 * j + 1] -= four_b * mu * dy;
        k[psi + 3 * i] += four_b * mu * dx;
        k[psi + 3 * i + 1] += four_b * mu * dy;
      }
    }
  }
  obstacle_sum = obstacles;
  collision_sum = collisions;
}

// sin and cos of a turn within one step.
OCP_INLINE void turn(const LaneProblem& p, V angle, V& s, V& c) {
  if (p.small_turns)
    vsincos_small(angle, s, c);
  else
    vsincos(angle, s, c);
}

// (cos, sin) of θ + δ from those of θ and δ.
OCP_INLINE void rotate(V c0, V s0, V cd, V sd, V& c, V& s) {
  c = c0 * cd - s0 * sd;
  s = s0 * cd + c0 * sd;
}

// The PMP system z = [x, ψ, ∫Σμ²(φ), ∫Σμ²(χ)] with the modes held over a step.
template <class Model, int R>
struct PmpLanes {
  static constexpr int kSize = R > 0 ? 6 * R + 2 : 0;
  const LaneProblem& p;
  const int robots;
  Store<2 * R> special_, u_;
  Store<R> v_, w_, cos0_, sin0_, cos_half_, sin_half_, cos_full_, sin_full_;
  V *special, *u, *v, *w;   // per lane: special values (m), held controls (m), rates (robots)
  V *cos0, *sin0;           // (cos θ, sin θ) at the step start, carried from step to step
  V *cos_half, *sin_half;   // at θ + ωh/2 (stages 2 and 3)
  V *cos_full, *sin_full;   // at θ + ωh (stage 4)

  PmpLanes(const LaneProblem& problem, Carver& c) : p(problem), robots(R > 0 ? R : problem.robots) {
    special = special_.data(c, p.m);
    u = u_.data(c, p.m);
    v = v_.data(c, robots);
    w = w_.data(c, robots);
    cos0 = cos0_.data(c, robots);
    sin0 = sin0_.data(c, robots);
    cos_half = cos_half_.data(c, robots);
    sin_half = sin_half_.data(c, robots);
    cos_full = cos_full_.data(c, robots);
    sin_full = sin_full_.data(c, robots);
  }
  int size() const { return 6 * robots + 2; }
  int integrals() const { return 6 * robots; }

  // Writes z(0) of vector q into lane l; returns t_lim.
  OCP_INLINE double load(int l, const double* q, V* z) {
    const int n = 3 * robots;
    double norm2 = 0.0;
    for (int i = 0; i < n; ++i) norm2 += q[i] * q[i];
    const double inv = norm2 > 0.0 ? 1.0 / __builtin_sqrt(norm2) : 0.0;  // (16): ψ(0) on the unit sphere
    for (int i = 0; i < n; ++i) {
      z[i] = put(z[i], l, p.x0[i]);
      z[n + i] = put(z[n + i], l, q[i] * inv);
    }
    z[2 * n] = put(z[2 * n], l, 0.0);
    z[2 * n + 1] = put(z[2 * n + 1], l, 0.0);
    for (int i = 0; i < 2 * robots; ++i) {
      const double s = q[n + 1 + i];
      special[i] = put(special[i], l, s < p.lower[i] ? p.lower[i] : (p.upper[i] < s ? p.upper[i] : s));
    }
    for (int j = 0; j < robots; ++j) {
      cos0[j] = put(cos0[j], l, __builtin_cos(p.x0[3 * j + 2]));
      sin0[j] = put(sin0[j], l, __builtin_sin(p.x0[3 * j + 2]));
    }
    return p.t_plus + q[n];
  }

  // Sample and hold: the modes from the state at the step start, then the stage angles' sines.
  OCP_INLINE void begin_step(const V* z, V h, V) {
    const int n = 3 * robots;
    const double e0 = p.epsilon0;
    for (int j = 0; j < robots; ++j) {
      if (!p.exact_trig) vsincos(z[3 * j + 2], sin0[j], cos0[j]);
      V s0, s1;
      Model::switching(cos0[j], sin0[j], z[n + 3 * j], z[n + 3 * j + 1], z[n + 3 * j + 2], s0, s1);
      const V sigma[2] = {s0, s1};
      for (int i = 0; i < 2; ++i) {
        const int c = 2 * j + i;
        u[c] = select(sigma[i] >= e0, splat(p.upper[c]), select(sigma[i] <= -e0, splat(p.lower[c]), special[c]));
      }
      Model::rates(u[2 * j], u[2 * j + 1], v[j], w[j]);
      if (p.exact_trig) {
        // θ̇ = ω is constant over the step, so the stage angles are θ₀ + ωh/2 and θ₀ + ωh exactly.
        V sh, ch;
        turn(p, 0.5 * h * w[j], sh, ch);
        cos_half[j] = cos0[j] * ch - sin0[j] * sh;
        sin_half[j] = sin0[j] * ch + cos0[j] * sh;
        const V cf = 1.0 - 2.0 * sh * sh, sf = 2.0 * sh * ch;
        cos_full[j] = cos0[j] * cf - sin0[j] * sf;
        sin_full[j] = sin0[j] * cf + cos0[j] * sf;
      }
    }
  }
  OCP_INLINE void end_step(const V*) {
    if (!p.exact_trig) return;
    for (int j = 0; j < robots; ++j) {
      cos0[j] = cos_full[j];
      sin0[j] = sin_full[j];
    }
  }

  // k = f(zs) at stage 0 (start), 1 (the two midpoints) or 2 (end).
  OCP_INLINE void rhs(int call, V, const V* zs, V* k, const Liveness& live) {
    const int n = 3 * robots;
    const int stage = call == 0 ? 0 : (call == 3 ? 2 : 1);  // start, the two midpoints, end
    for (int j = 0; j < robots; ++j) {
      V c, s;
      if (!p.exact_trig) {
        if (stage == 0) {
          c = cos0[j];
          s = sin0[j];
        } else {
          vsincos(zs[3 * j + 2], s, c);
        }
      } else {
        c = stage == 0 ? cos0[j] : (stage == 1 ? cos_half[j] : cos_full[j]);
        s = stage == 0 ? sin0[j] : (stage == 1 ? sin_half[j] : sin_full[j]);
      }
      const V vj = v[j];
      k[3 * j] = vj * c;
      k[3 * j + 1] = vj * s;
      k[3 * j + 2] = w[j];
      k[n + 3 * j] = V{};
      k[n + 3 * j + 1] = V{};
      k[n + 3 * j + 2] = vj * (zs[n + 3 * j] * s - zs[n + 3 * j + 1] * c);
    }
    penalties<true, R>(p, live, zs, k, n, k[2 * n], k[2 * n + 1]);
  }
};

// The direct method's system z = [x, ∫Σμ²(φ), ∫Σμ²(χ)] under piecewise-linear clipped controls,
// which vary within a step: θ is not affine there, so every stage takes its own sincos.
template <class Model, int R>
struct DirectLanes {
  static constexpr int kSize = R > 0 ? 3 * R + 2 : 0;
  const LaneProblem& p;
  const int robots;
  const double* q[W];  // each lane's search vector (the caller's batch outlives the call)
  // Per lane, the nodes k, k+1, k+2 of each control around the segment k the step starts in:
  // every stage time of the step lies in segment k or k+1. Reloaded when k changes (every Δt).
  V segment;
  Store<2 * R> node0_, node1_, node2_;
  Store<3 * R> v_, w_;
  V *node0, *node1, *node2;
  V *v, *w;  // rates at the step's three stage times, robots each
  V u[2];    // scratch: one robot's controls
  // With exact trigonometry: (cos θ, sin θ) at the step start, carried by angle addition; every
  // stage angle is θ plus a turn of at most h·|ω|max, whose sine a short series gives.
  Store<R> cos0_, sin0_, theta0_;
  V *cos0, *sin0, *theta0;

  DirectLanes(const LaneProblem& problem, Carver& c)
      : p(problem), robots(R > 0 ? R : problem.robots), segment(splat(-1.0)) {
    node0 = node0_.data(c, p.m);
    node1 = node1_.data(c, p.m);
    node2 = node2_.data(c, p.m);
    v = v_.data(c, 3 * robots);
    w = w_.data(c, 3 * robots);
    cos0 = cos0_.data(c, robots);
    sin0 = sin0_.data(c, robots);
    theta0 = theta0_.data(c, robots);
    for (int i = 0; i < 2 * robots; ++i) node0[i] = node1[i] = node2[i] = V{};
    for (int j = 0; j < robots; ++j) cos0[j] = sin0[j] = theta0[j] = V{};
    for (int l = 0; l < W; ++l) q[l] = nullptr;
  }
  int size() const { return 3 * robots + 2; }
  int integrals() const { return 3 * robots; }

  OCP_INLINE double load(int l, const double* vec, V* z) {
    q[l] = vec;
    segment = put(segment, l, -1.0);  // reload the nodes at the first step
    for (int j = 0; j < robots; ++j) {
      cos0[j] = put(cos0[j], l, __builtin_cos(p.x0[3 * j + 2]));
      sin0[j] = put(sin0[j], l, __builtin_sin(p.x0[3 * j + 2]));
    }
    const int n = 3 * robots;
    for (int i = 0; i < n; ++i) z[i] = put(z[i], l, p.x0[i]);
    z[n] = put(z[n], l, 0.0);
    z[n + 1] = put(z[n + 1], l, 0.0);
    return p.t_plus + vec[p.dimension - 1];
  }

  // The node index and fraction of time ts as DirectEvaluator::control_at computes them.
  OCP_INLINE void node_of(V ts, V& kf, V& s) const {
    const int K = p.nodes;
    const V r = ts / p.node_dt;
    kf = vfloor(r);
    s = r - kf;
    const auto after = kf >= static_cast<double>(K - 1);
    const auto before = kf < 0.0;
    kf = select(after, splat(K - 1), select(before, V{}, kf));
    s = select(after | before, V{}, s);
  }

  // u(ts) linear between nodes, held after the last, clipped; then the robots' rates into slot.
  OCP_INLINE void rates_at(V ts, int slot) {
    V kf, s;
    node_of(ts, kf, s);
    const auto second = kf != segment;  // in segment k + 1
    for (int j = 0; j < robots; ++j) {
      for (int i = 0; i < 2; ++i) {
        const int c = 2 * j + i;
        const V a = select(second, node1[c], node0[c]), b = select(second, node2[c], node1[c]);
        const V raw = select(s == 0.0, a, a + (b - a) * s);
        const double lo = p.lower[c], hi = p.upper[c];
        u[i] = select(raw < lo, splat(lo), select(hi < raw, splat(hi), raw));
      }
      Model::rates(u[0], u[1], v[slot * robots + j], w[slot * robots + j]);
    }
  }

  OCP_INLINE void begin_step(const V* z, V h, V t) {
    for (int j = 0; j < robots; ++j) theta0[j] = z[3 * j + 2];
    V kf, s;
    node_of(t, kf, s);
    const auto moved = kf != segment;
    if (any(moved)) {
      const int K = p.nodes;
      for (int l = 0; l < W; ++l) {
        if (!moved[l]) continue;
        const double kl = get(kf, l);
        const long k0 = q[l] && kl >= 0.0 && kl < K ? static_cast<long>(kl) : 0;  // NaN: an idle lane
        const long k1 = k0 + 1 < K ? k0 + 1 : k0, k2 = k1 + 1 < K ? k1 + 1 : k1;
        for (int c = 0; c < 2 * robots; ++c) {
          const double* nodes = q[l] ? q[l] + c * K : p.x0;
          node0[c] = put(node0[c], l, nodes[k0]);
          node1[c] = put(node1[c], l, nodes[k1]);
          node2[c] = put(node2[c], l, nodes[k2]);
        }
      }
      segment = kf;
    }
    rates_at(t, 0);
    rates_at(t + 0.5 * h, 1);
    rates_at(t + h, 2);
  }
  OCP_INLINE void end_step(const V* z) {
    if (!p.exact_trig) return;
    for (int j = 0; j < robots; ++j) {
      V sd, cd;
      turn(p, z[3 * j + 2] - theta0[j], sd, cd);
      rotate(cos0[j], sin0[j], cd, sd, cos0[j], sin0[j]);
    }
  }

  OCP_INLINE void rhs(int call, V, const V* zs, V* k, const Liveness& live) {
    const int slot = call == 0 ? 0 : (call == 3 ? 2 : 1);  // rates at the start, midpoint, end
    for (int j = 0; j < robots; ++j) {
      V s, c;
      if (!p.exact_trig) {
        vsincos(zs[3 * j + 2], s, c);
      } else if (call == 0) {
        c = cos0[j];
        s = sin0[j];
      } else {
        V sd, cd;
        turn(p, zs[3 * j + 2] - theta0[j], sd, cd);
        rotate(cos0[j], sin0[j], cd, sd, c, s);
      }
      const V vj = v[slot * robots + j];
      k[3 * j] = vj * c;
      k[3 * j + 1] = vj * s;
      k[3 * j + 2] = w[slot * robots + j];
    }
    penalties<false, R>(p, live, zs, nullptr, 0, k[3 * robots], k[3 * robots + 1]);
  }
};

// Σ_j ‖x^j − x^{j,f}‖ − ε, as Group::terminal_error_sum.
template <int R>
OCP_INLINE V stop_function(const LaneProblem& p, const V* z) {
  const int robots = R > 0 ? R : p.robots;
  V sum{};
  for (int j = 0; j < robots; ++j) {
    V s{};
    for (int i = 0; i < 3; ++i) {
      const V e = z[3 * j + i] - p.target[3 * j + i];
      s += e * e;
    }
    sum += vsqrt(s);
  }
  return sum - p.epsilon;
}

// The stop function where a lane may stop. On the step grid only its sign matters, and Σδ ≥ δ_j:
// when in every checked lane some robot alone is farther than ε from its target, no lane stops and
// the square roots are skipped (the value returned is then positive, as Σδ − ε is).
template <int R, class Mask>
OCP_INLINE V early_stop_function(const LaneProblem& p, const V* z, Mask check) {
  if (p.continuous_stop) return stop_function<R>(p, z);  // the interpolation needs the value
  const int robots = R > 0 ? R : p.robots;
  const double far2 = p.epsilon * p.epsilon * (1.0 + 1e-12);
  auto far = V{} > 1.0;  // all false
  for (int j = 0; j < robots; ++j) {
    V s{};
    for (int i = 0; i < 3; ++i) {
      const V e = z[3 * j + i] - p.target[3 * j + i];
      s += e * e;
    }
    far = far | (s > far2);
  }
  if (!any(check & (far == 0))) return splat(1.0);
  return stop_function<R>(p, z);
}

template <int R>
OCP_INLINE double stop_function_lane(const LaneProblem& p, const V* z, int l) {
  const int robots = R > 0 ? R : p.robots;
  double sum = 0.0;
  for (int j = 0; j < robots; ++j) {
    double s = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = get(z[3 * j + i], l) - p.target[3 * j + i];
      s += e * e;
    }
    sum += __builtin_sqrt(s);
  }
  return sum - p.epsilon;
}

template <class System, int R>
void integrate(const LaneProblem& p, LaneFeed& feed, double* work) {
  constexpr double kTiny = 1e-12;  // as integrate_rk4
  Carver carve{work};
  System sys(p, carve);
  const int zs = System::kSize > 0 ? System::kSize : sys.size(), n = R > 0 ? 3 * R : p.n;
  const int integrals = sys.integrals();
  Store<System::kSize> z_, z0_, k_, acc_, tmp_;
  V* z = z_.data(carve, zs);
  V* z0 = z0_.data(carve, zs);
  V* k = k_.data(carve, zs);
  V* acc = acc_.data(carve, zs);
  V* tmp = tmp_.data(carve, zs);
  double* state = reinterpret_cast<double*>(carve.take((n + 2 + W - 1) / W));
  for (int i = 0; i < zs; ++i) z[i] = z0[i] = V{};
  V t{}, t_end{}, g0{};
  int vec[W], step[W];
  bool busy[W];
  for (int l = 0; l < W; ++l) {
    vec[l] = -1;
    step[l] = 0;
    busy[l] = false;
  }

  auto finish = [&](int l, int status, double t_final, long steps) {
    busy[l] = false;
    LaneOutcome o;
    o.status = status;
    o.steps = steps;
    o.t_final = t_final;
    for (int c = 0; c < n; ++c) state[c] = get(z[c], l);
    state[n] = get(z[integrals], l);
    state[n + 1] = get(z[integrals + 1], l);
    feed.done(feed.context, vec[l], o, state);
  };
  // Puts the next vector that needs at least one step into lane l.
  auto refill = [&](int l) {
    const double* q;
    int tag;
    while (feed.next(feed.context, &q, &tag)) {
      vec[l] = tag;
      const double te = sys.load(l, q, z);
      step[l] = 0;
      const double g = stop_function_lane<R>(p, z, l);
      if (g < 0.0) {
        finish(l, kEarlyStop, 0.0, 0);
        continue;
      }
      if (!(0.0 < te - kTiny)) {
        finish(l, kTimeLimit, te, 0);
        continue;
      }
      t = put(t, l, 0.0);
      t_end = put(t_end, l, te);
      g0 = put(g0, l, g);
      busy[l] = true;
      return;
    }
  };

  while (true) {
    bool running = false;
    for (int l = 0; l < W; ++l) {
      if (!busy[l]) refill(l);
      running |= busy[l];
    }
    if (!running) break;
    int k_grid[W];
    for (int l = 0; l < W; ++l) k_grid[l] = step[l] < p.steps ? step[l] : p.steps - 1;
    const V h_grid = gather(p.h, k_grid), check_grid = gather(p.check, k_grid);
    const V remaining = t_end - t;
    const V h = select(remaining < h_grid, remaining, h_grid);
    const auto check = (check_grid != 0.0) | (t + h >= t_end - kTiny);
    if (p.continuous_stop)
      for (int i = 0; i < zs; ++i) z0[i] = z[i];
    sys.begin_step(z, h, t);
    Liveness live;
    find_live_terms<R>(p, z, h, live);
    const V half = 0.5 * h, sixth = h / 6.0;
    const V t_half = t + 0.5 * h, t_full = t + h;
    // k1 + 2k2 + 2k3 + k4 summed as it comes, in the scalar path's order.
    sys.rhs(0, t, z, k, live);
    for (int i = 0; i < zs; ++i) {
      acc[i] = k[i];
      tmp[i] = z[i] + half * k[i];
    }
    sys.rhs(1, t_half, tmp, k, live);
    for (int i = 0; i < zs; ++i) {
      acc[i] = acc[i] + 2.0 * k[i];
      tmp[i] = z[i] + half * k[i];
    }
    sys.rhs(2, t_half, tmp, k, live);
    for (int i = 0; i < zs; ++i) {
      acc[i] = acc[i] + 2.0 * k[i];
      tmp[i] = z[i] + h * k[i];
    }
    sys.rhs(3, t_full, tmp, k, live);
    V finite_probe{};  // x·0 is NaN exactly when x is not finite
    for (int i = 0; i < zs; ++i) {
      z[i] += sixth * (acc[i] + k[i]);
      finite_probe += z[i] * 0.0;
    }
    sys.end_step(z);
    const auto bad = finite_probe != finite_probe;
    const V g1 = select(check, early_stop_function<R>(p, z, check), splat(1.0));
    const auto early = (g1 < 0.0) & (bad == 0);
    V t_final = t_full;
    if (p.continuous_stop && any(early)) {
      // Place the crossing of Σδ = ε by linear interpolation inside the step.
      const V s = g0 / (g0 - g1);
      for (int i = 0; i < zs; ++i) z[i] = select(early, z0[i] + s * (z[i] - z0[i]), z[i]);
      t_final = select(early, t + s * h, t_full);
    }
    g0 = g1;
    const V t_start = t;
    t = t_full;
    const auto time_up = (t < t_end - kTiny) == 0;
    if (any(bad | early | time_up)) {
      for (int l = 0; l < W; ++l) {
        if (!busy[l]) continue;
        const long steps = step[l] + 1;
        if (bad[l]) finish(l, kNonFinite, get(t_start, l), steps);
        else if (early[l]) finish(l, kEarlyStop, get(t_final, l), steps);
        else if (time_up[l]) finish(l, kTimeLimit, get(t_end, l), steps);
      }
    }
    for (int l = 0; l < W; ++l) ++step[l];
  }
}

template <class Model, int R>
void run_sized(const LaneProblem& p, LaneFeed& feed, double* work) {
  if (p.scheme == Scheme::kPmp)
    integrate<PmpLanes<Model, R>, R>(p, feed, work);
  else
    integrate<DirectLanes<Model, R>, R>(p, feed, work);
}

// Groups of 2, 4, 8 and 16 robots get a kernel with the size fixed at compile time; others the
// same kernel with the size read at run time.
template <class Model>
void run_model(const LaneProblem& p, LaneFeed& feed, double* work) {
  switch (p.robots) {
    case 2: return run_sized<Model, 2>(p, feed, work);
    case 4: return run_sized<Model, 4>(p, feed, work);
    case 8: return run_sized<Model, 8>(p, feed, work);
    case 16: return run_sized<Model, 16>(p, feed, work);
    default: return run_sized<Model, 0>(p, feed, work);
  }
}

// The entry points of this instruction set (see lane_kernels.hpp).
int lane_count() { return W; }
long workspace_doubles(const LaneProblem& p) { return work_doubles(p); }
void evaluate(const LaneProblem& p, LaneFeed& feed, double* work) {
  if (p.model == HeadingModel::kDifferentialDrive)
    run_model<HeadingLanes<models::DifferentialDrive>>(p, feed, work);
  else
    run_model<HeadingLanes<models::Unicycle>>(p, feed, work);
}
void sincos(const double* x, double* s, double* c, int count) {
  for (int i = 0; i < count; i += W) {
    V xv{}, sv, cv;
    for (int l = 0; l < W && i + l < count; ++l) xv[l] = x[i + l];
    vsincos(xv, sv, cv);
    for (int l = 0; l < W && i + l < count; ++l) {
      s[i + l] = sv[l];
      c[i + l] = cv[l];
    }
  }
}

}  // namespace ocp_group::lanes::OCP_LANE_NS
