// The direct method's system over lanes. Included by lane_kernel.inc inside one instruction set's
// namespace.

// The direct method's system z = [x, ∫Σμ²(φ), ∫Σμ²(χ)] under piecewise-linear clipped controls,
// which vary within a step: θ is not affine there, so each stage angle is θ₀ plus its own turn.
template <class Model, int R>
struct DirectLanes {
  static constexpr int kSize = R > 0 ? 3 * R + 2 : 0;
  const LaneProblem& p;
  const int group;  // the group size, read only when R = 0
  // The group size as a constant when R is fixed: a member read would be reloaded after every call
  // out of the step (the lane refill), and the per-robot loops would not unroll into registers.
  OCP_INLINE int robots() const { return R > 0 ? R : group; }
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
      : p(problem), group(problem.robots), segment(splat(-1.0)) {
    node0 = node0_.data(c, p.m);
    node1 = node1_.data(c, p.m);
    node2 = node2_.data(c, p.m);
    v = v_.data(c, 3 * robots());
    w = w_.data(c, 3 * robots());
    cos0 = cos0_.data(c, robots());
    sin0 = sin0_.data(c, robots());
    theta0 = theta0_.data(c, robots());
    for (int i = 0; i < 2 * robots(); ++i) node0[i] = node1[i] = node2[i] = V{};
    for (int j = 0; j < robots(); ++j) cos0[j] = sin0[j] = theta0[j] = V{};
    for (int l = 0; l < W; ++l) q[l] = nullptr;
  }
  int size() const { return 3 * robots() + 2; }
  int integrals() const { return 3 * robots(); }
  // The direct method's controls vary within a step; it has no penalty-free step (see PmpLanes).
  static constexpr bool kRobotSteps = false;
  OCP_INLINE bool robot_by_robot(const Liveness&) const { return false; }
  OCP_INLINE void robot_steps(V*, V, V&, const Liveness&) {}

  OCP_INLINE double load(int l, const double* vec, V* z) {
    q[l] = vec;
    segment = put(segment, l, -1.0);  // reload the nodes at the first step
    for (int j = 0; j < robots(); ++j) {
      cos0[j] = put(cos0[j], l, __builtin_cos(p.x0[3 * j + 2]));
      sin0[j] = put(sin0[j], l, __builtin_sin(p.x0[3 * j + 2]));
    }
    const int n = 3 * robots();
    for (int i = 0; i < n; ++i) z[i] = put(z[i], l, p.x0[i]);
    z[n] = put(z[n], l, 0.0);
    z[n + 1] = put(z[n + 1], l, 0.0);
    return p.t_plus + vec[p.time_index];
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
    for (int j = 0; j < robots(); ++j) {
      for (int i = 0; i < 2; ++i) {
        const int c = 2 * j + i;
        const V a = select(second, node1[c], node0[c]), b = select(second, node2[c], node1[c]);
        const V raw = select(s == 0.0, a, a + (b - a) * s);
        const double lo = p.lower[c], hi = p.upper[c];
        u[i] = select(raw < lo, splat(lo), select(hi < raw, splat(hi), raw));
      }
      Model::rates(u[0], u[1], v[slot * robots() + j], w[slot * robots() + j]);
    }
  }

  OCP_INLINE void begin_step(const V* z, V h, V t) {
    for (int j = 0; j < robots(); ++j) theta0[j] = z[3 * j + 2];
    V kf, s;
    node_of(t, kf, s);
    const bool reloaded = any(segment < 0.0);  // some lane has just taken a new vector
    const auto moved = kf != segment;
    if (any(moved)) {
      const int K = p.nodes;
      for (int l = 0; l < W; ++l) {
        if (!moved[l]) continue;
        const double kl = get(kf, l);
        const long k0 = q[l] && kl >= 0.0 && kl < K ? static_cast<long>(kl) : 0;  // NaN: an idle lane
        const long k1 = k0 + 1 < K ? k0 + 1 : k0, k2 = k1 + 1 < K ? k1 + 1 : k1;
        for (int c = 0; c < 2 * robots(); ++c) {
          const double* nodes = q[l] ? q[l] + c * K : p.x0;
          node0[c] = put(node0[c], l, nodes[k0]);
          node1[c] = put(node1[c], l, nodes[k1]);
          node2[c] = put(node2[c], l, nodes[k2]);
        }
      }
      segment = kf;
    }
    // The rates at the step start are those at the last step's end: the same time t + h, bit for
    // bit, and the same node values (a step ends at the latest on the next node, so the segment
    // moves by at most one and the reload above keeps the nodes the last step read). Only a lane
    // that has just taken a new vector has none, and then all lanes recompute them (equal bits).
    if (reloaded) {
      rates_at(t, 0);
    } else {
      for (int j = 0; j < robots(); ++j) {
        v[j] = v[2 * robots() + j];
        w[j] = w[2 * robots() + j];
      }
    }
    rates_at(t + 0.5 * h, 1);
    rates_at(t + h, 2);
  }
  OCP_INLINE void end_step(const V* z) {
    if (!p.exact_trig) return;
    for (int j = 0; j < robots(); ++j) {
      V sd, cd;
      turn(p, z[3 * j + 2] - theta0[j], sd, cd);
      rotate(cos0[j], sin0[j], cd, sd, cos0[j], sin0[j]);
    }
  }

  OCP_INLINE void rhs(int call, V, const V* zs, V* k, const Liveness& live) {
    const int slot = call == 0 ? 0 : (call == 3 ? 2 : 1);  // rates at the start, midpoint, end
    for (int j = 0; j < robots(); ++j) {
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
      const V vj = v[slot * robots() + j];
      k[3 * j] = vj * c;
      k[3 * j + 1] = vj * s;
      k[3 * j + 2] = w[slot * robots() + j];
    }
    penalties<false, R>(p, live, zs, nullptr, 0, k[3 * robots()], k[3 * robots() + 1]);
  }
};
