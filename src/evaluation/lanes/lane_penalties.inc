// The phase-constraint penalties over lanes, and the test that lets a step skip the terms that are
// zero. Included by lane_kernel.inc inside one instruction set's namespace.

// Which penalty terms can be non-zero anywhere in a step, in any lane that holds a vector: a stage
// point lies within √2·h·|v|max of the step's start, so a robot farther than r + 1.5·h·|v|max from
// an obstacle (or two robots farther than d + both margins apart) contributes exact zeros, which the
// step skips. The result is bit-identical to computing them. The radii squared are the problem's
// (LaneProblem::obstacle_reach2, pair_reach2, with the grid's longest step for h).
constexpr int kMaxLiveObstacles = 32;
struct Liveness {
  bool all = true;
  bool pairs = true;                     // some collision term may be non-zero (or all)
  unsigned obstacle[kMaxLiveObstacles];  // bit j: robot j may be inside obstacle o
  unsigned pair[16] = {};                // bit i of pair[j]: robots j < i may be too close
};

// active: the lanes that hold a vector (an idle lane's stale state must not make terms live).
template <int R, class Mask>
OCP_INLINE void find_live_terms(const LaneProblem& p, const V* z, Mask active, Liveness& live) {
  live.all = !(R > 0 && R <= 16 && p.obstacles <= kMaxLiveObstacles);
  live.pairs = true;
  if (live.all) return;
  constexpr int robots = R > 0 ? R : 1;
  unsigned any_pair = 0;
  for (int o = 0; o < p.obstacles; ++o) {
    const double* ob = p.obstacle + 3 * o;
    const double* reach2 = p.obstacle_reach2 + robots * o;
    unsigned bits = 0;
    for (int j = 0; j < robots; ++j) {
      const V dx = ob[0] - z[3 * j], dy = ob[1] - z[3 * j + 1];
      if (any(active & (dx * dx + dy * dy <= reach2[j]))) bits |= 1u << j;
    }
    live.obstacle[o] = bits;
  }
  for (int j = 0; j < robots; ++j) {
    unsigned bits = 0;
    for (int i = j + 1; i < robots; ++i) {
      const V dx = z[3 * j] - z[3 * i], dy = z[3 * j + 1] - z[3 * i + 1];
      if (any(active & (dx * dx + dy * dy <= p.pair_reach2[robots * j + i]))) bits |= 1u << i;
    }
    live.pair[j] = bits;
    any_pair |= bits;
  }
  live.pairs = any_pair != 0;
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
