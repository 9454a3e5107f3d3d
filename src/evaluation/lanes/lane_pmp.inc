// The PMP system over lanes. Included by lane_kernel.inc inside one instruction set's namespace.

// The PMP system z = [x, ψ, ∫Σμ²(φ), ∫Σμ²(χ)] with the modes held over a step.
template <class Model, int R>
struct PmpLanes {
  static constexpr int kSize = R > 0 ? 6 * R + 2 : 0;
  const LaneProblem& p;
  const int group;  // the group size, read only when R = 0
  // The group size as a constant when R is fixed: a member read would be reloaded after every call
  // out of the step (the lane refill), and the per-robot loops would not unroll into registers.
  OCP_INLINE int robots() const { return R > 0 ? R : group; }
  Store<2 * R> special_, u_;
  Store<R> v_, w_, cos0_, sin0_, cos_half_, sin_half_, cos_full_, sin_full_;
  V *special, *u, *v, *w;   // per lane: special values (m), held controls (m), rates (robots)
  V *cos0, *sin0;           // (cos θ, sin θ) at the step start, carried from step to step
  V *cos_half, *sin_half;   // at θ + ωh/2 (stages 2 and 3)
  V *cos_full, *sin_full;   // at θ + ωh (stage 4)

  PmpLanes(const LaneProblem& problem, Carver& c) : p(problem), group(problem.robots) {
    special = special_.data(c, p.m);
    u = u_.data(c, p.m);
    v = v_.data(c, robots());
    w = w_.data(c, robots());
    cos0 = cos0_.data(c, robots());
    sin0 = sin0_.data(c, robots());
    cos_half = cos_half_.data(c, robots());
    sin_half = sin_half_.data(c, robots());
    cos_full = cos_full_.data(c, robots());
    sin_full = sin_full_.data(c, robots());
  }
  int size() const { return 6 * robots() + 2; }
  int integrals() const { return 6 * robots(); }

  // Writes z(0) of vector q into lane l; returns t_lim.
  OCP_INLINE double load(int l, const double* vec, V* z) {
    const int n = 3 * robots();
    const double* q = vec + p.costate_begin;
    double norm2 = 0.0;
    for (int i = 0; i < n; ++i) norm2 += q[i] * q[i];
    const double inv = norm2 > 0.0 ? 1.0 / __builtin_sqrt(norm2) : 0.0;  // (16): ψ(0) on the unit sphere
    for (int i = 0; i < n; ++i) {
      z[i] = put(z[i], l, p.x0[i]);
      z[n + i] = put(z[n + i], l, q[i] * inv);
    }
    z[2 * n] = put(z[2 * n], l, 0.0);
    z[2 * n + 1] = put(z[2 * n + 1], l, 0.0);
    for (int i = 0; i < 2 * robots(); ++i) {
      const double s = vec[p.special_begin + i];
      special[i] = put(special[i], l, s < p.lower[i] ? p.lower[i] : (p.upper[i] < s ? p.upper[i] : s));
    }
    for (int j = 0; j < robots(); ++j) {
      cos0[j] = put(cos0[j], l, __builtin_cos(p.x0[3 * j + 2]));
      sin0[j] = put(sin0[j], l, __builtin_sin(p.x0[3 * j + 2]));
    }
    return p.t_plus + vec[p.time_index];
  }

  // Sample and hold: the modes from the state at the step start, then the stage angles' sines.
  OCP_INLINE void begin_step(const V* z, V h, V) {
    for (int j = 0; j < robots(); ++j) begin_robot(j, z, h);
  }
  // Robot j's share of begin_step.
  OCP_INLINE void begin_robot(int j, const V* z, V h) {
    const int n = 3 * robots();
    const double e0 = p.epsilon0;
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

  // Whether the step is taken robot by robot (robot_steps): no collision term can be non-zero in
  // any lane, so the robots interact only through the penalty integrals.
  static constexpr bool kRobotSteps = R > 0;
  static constexpr int kRobotStepObstacles = 8;
  OCP_INLINE bool robot_by_robot(const Liveness& live) const {
    return kRobotSteps && !live.all && !live.pairs && p.exact_trig && p.robot_steps &&
           p.obstacles <= kRobotStepObstacles;
  }

  // The whole RK4 step (begin_step, the four rhs calls and the combination in integrate) robot by
  // robot: one robot's stage values stay in registers, where the full step holds all robots' four
  // stages at once and spills. It performs the full step's arithmetic on the same operands in the
  // same order, without the terms that are exact zeros, so the result is bit-identical:
  //  - a robot with no live obstacle term has zero ψx, ψy rates: each stage point is ψ + (h/2)·0 =
  //    ψ + 0 (+0 for −0, hence the add), and so is the step's end; stages 2 and 3 then see the same
  //    angle θ₀ + ωh/2 and the same ψ, so k3 = k2 exactly (free_robot);
  //  - a robot with live obstacle terms takes the four stages of its own six states (obstacle_robot);
  //    its μ at each stage are kept, and the obstacle integral sums them afterwards in the order of
  //    penalties() (obstacles outer, robots inner);
  //  - the collision integral gains +0 and stays as it is (it is ≥ +0), and so does the obstacle
  //    integral when no obstacle term is live.
  // Rounding: the full step computes the stage rates in rhs, whose penalty branches end the basic
  // block, and -ffp-contract fuses a product into an addition only within one block, so there every
  // rate is a rounded product; rounded() keeps the products here from being fused instead.
  // Adds x·0 of the new state to probe (NaN when x is not finite), as integrate does.
  OCP_INLINE void robot_steps(V* z, V h, V& probe, const Liveness& live) {
    constexpr int kR = R > 0 ? R : 1;
    V mu[4][kRobotStepObstacles][kR];  // live obstacle terms' μ per stage, obstacle and robot
    unsigned any_obstacle = 0;
    for (int j = 0; j < robots(); ++j) {
      unsigned near = 0;  // bit o: obstacle o's term may be non-zero for robot j
      for (int o = 0; o < p.obstacles; ++o) near |= (live.obstacle[o] >> j & 1u) << o;
      any_obstacle |= near;
      begin_robot(j, z, h);
      if (near == 0)
        free_robot(j, z, h, probe);
      else
        obstacle_robot(j, z, h, near, mu, probe);
    }
    if (any_obstacle == 0) return;
    V k[4];  // Σ μ²(φ) at the four stages
    for (int stage = 0; stage < 4; ++stage) {
      V sum{};
      for (int o = 0; o < p.obstacles; ++o)
        for (int j = 0; j < robots(); ++j)
          if (live.obstacle[o] >> j & 1u) sum += mu[stage][o][j] * mu[stage][o][j];
      k[stage] = sum;
    }
    V& integral = z[6 * robots()];
    V acc = k[0];
    acc = acc + 2.0 * k[1];
    acc = acc + 2.0 * k[2];
    integral += (h / 6.0) * (acc + k[3]);
    probe += integral * 0.0;
  }

  // Robot j's step when none of its penalty terms can be non-zero (after begin_robot).
  OCP_INLINE void free_robot(int j, V* z, V h, V& probe) {
    const int n = 3 * robots();
    const V sixth = h / 6.0;
    const V vj = v[j], wj = w[j];
    const V px = z[n + 3 * j] + 0.0, py = z[n + 3 * j + 1] + 0.0;  // ψ at stages 2-4 and at the end
    const V kx1 = rounded(vj * cos0[j]), ky1 = rounded(vj * sin0[j]);
    const V kp1 = rounded(vj * (z[n + 3 * j] * sin0[j] - z[n + 3 * j + 1] * cos0[j]));
    const V kx2 = rounded(vj * cos_half[j]), ky2 = rounded(vj * sin_half[j]);
    const V kp2 = rounded(vj * (px * sin_half[j] - py * cos_half[j]));
    const V kx4 = rounded(vj * cos_full[j]), ky4 = rounded(vj * sin_full[j]);
    const V kp4 = rounded(vj * (px * sin_full[j] - py * cos_full[j]));
    V ax = kx1, ay = ky1, at = wj, ap = kp1;  // k1 + 2k2 + 2k3 (+ k4 below), in integrate's order
    ax = ax + 2.0 * kx2;
    ay = ay + 2.0 * ky2;
    at = at + 2.0 * wj;
    ap = ap + 2.0 * kp2;
    ax = ax + 2.0 * kx2;
    ay = ay + 2.0 * ky2;
    at = at + 2.0 * wj;
    ap = ap + 2.0 * kp2;
    z[3 * j] += sixth * (ax + kx4);
    z[3 * j + 1] += sixth * (ay + ky4);
    z[3 * j + 2] += sixth * (at + wj);
    z[n + 3 * j] = px;
    z[n + 3 * j + 1] = py;
    z[n + 3 * j + 2] += sixth * (ap + kp4);
    for (int i = 0; i < 3; ++i) probe += z[3 * j + i] * 0.0 + z[n + 3 * j + i] * 0.0;
  }

  // Robot j's step when some of its obstacle terms (bits of near) may be non-zero, but no collision
  // term (after begin_robot): rhs and penalties() restricted to its states, the RK4 combination of
  // integrate on them. Writes the terms' μ to mu[stage][o][j].
  OCP_INLINE void obstacle_robot(int j, V* z, V h, unsigned near, V (*mu)[kRobotStepObstacles][R > 0 ? R : 1],
                                 V& probe) {
    const int n = 3 * robots();
    const V half = 0.5 * h, sixth = h / 6.0;
    const V vj = v[j], wj = w[j];
    const double four_a = 4.0 * p.a;
    const V x = z[3 * j], y = z[3 * j + 1], px = z[n + 3 * j], py = z[n + 3 * j + 1];
    V kx, ky, kpx, kpy, kp;
    // Robot j's rates at a stage point, as rhs with penalties().
    auto rates = [&](int stage, V sx, V sy, V spx, V spy, V c, V s) {
      kx = rounded(vj * c);
      ky = rounded(vj * s);
      kp = rounded(vj * (spx * s - spy * c));
      kpx = V{};
      kpy = V{};
      for (int o = 0; o < p.obstacles; ++o) {
        if (!(near >> o & 1u)) continue;
        const double* ob = p.obstacle + 3 * o;
        const V dx = ob[0] - sx, dy = ob[1] - sy;
        const V phi = ob[2] * ob[2] - dx * dx - dy * dy;
        const V m = select(phi > 0.0, phi, V{});
        mu[stage][o][j] = m;
        kpx += four_a * m * dx;
        kpy += four_a * m * dy;
      }
    };
    rates(0, x, y, px, py, cos0[j], sin0[j]);
    V ax = kx, ay = ky, at = wj, apx = kpx, apy = kpy, ap = kp;
    rates(1, x + half * kx, y + half * ky, px + half * kpx, py + half * kpy, cos_half[j], sin_half[j]);
    ax = ax + 2.0 * kx;
    ay = ay + 2.0 * ky;
    at = at + 2.0 * wj;
    apx = apx + 2.0 * kpx;
    apy = apy + 2.0 * kpy;
    ap = ap + 2.0 * kp;
    rates(2, x + half * kx, y + half * ky, px + half * kpx, py + half * kpy, cos_half[j], sin_half[j]);
    ax = ax + 2.0 * kx;
    ay = ay + 2.0 * ky;
    at = at + 2.0 * wj;
    apx = apx + 2.0 * kpx;
    apy = apy + 2.0 * kpy;
    ap = ap + 2.0 * kp;
    rates(3, x + h * kx, y + h * ky, px + h * kpx, py + h * kpy, cos_full[j], sin_full[j]);
    z[3 * j] += sixth * (ax + kx);
    z[3 * j + 1] += sixth * (ay + ky);
    z[3 * j + 2] += sixth * (at + wj);
    z[n + 3 * j] += sixth * (apx + kpx);
    z[n + 3 * j + 1] += sixth * (apy + kpy);
    z[n + 3 * j + 2] += sixth * (ap + kp);
    for (int i = 0; i < 3; ++i) probe += z[3 * j + i] * 0.0 + z[n + 3 * j + i] * 0.0;
  }
  OCP_INLINE void end_step(const V*) {
    if (!p.exact_trig) return;
    for (int j = 0; j < robots(); ++j) {
      cos0[j] = cos_full[j];
      sin0[j] = sin_full[j];
    }
  }

  // k = f(zs) at stage 0 (start), 1 (the two midpoints) or 2 (end).
  OCP_INLINE void rhs(int call, V, const V* zs, V* k, const Liveness& live) {
    const int n = 3 * robots();
    const int stage = call == 0 ? 0 : (call == 3 ? 2 : 1);  // start, the two midpoints, end
    for (int j = 0; j < robots(); ++j) {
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
