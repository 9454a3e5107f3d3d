// The PMP system over lanes. Included by lane_kernel.inc inside one instruction set's namespace.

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
    for (int j = 0; j < robots; ++j) begin_robot(j, z, h);
  }
  // Robot j's share of begin_step.
  OCP_INLINE void begin_robot(int j, const V* z, V h) {
    const int n = 3 * robots;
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

  // Whether the step may take free_step: every penalty term is provably zero in every lane.
  static constexpr bool kFreeSteps = true;
  OCP_INLINE bool penalty_free(const Liveness& live) const {
    return live.none && p.exact_trig && p.penalty_free_steps;
  }

  // The whole RK4 step (begin_step, the four rhs calls and the combination of integrate) when no
  // penalty term is live, robot by robot: without penalties the robots do not interact, so one
  // robot's stage values stay in registers instead of all robots' four stages at once (which spill).
  // The dropped terms are exact zeros, and what remains is the full step's arithmetic on the same
  // operands in the same order, so the result is bit-identical:
  //  - ψx, ψy have zero rates: each stage point is ψ + (h/2)·0 = ψ + 0 (+0 for −0, hence the add),
  //    and so is the step's end; the penalty integrals gain +0 and stay as they are (they are ≥ +0);
  //  - stages 2 and 3 see the same angle θ₀ + ωh/2 and the same ψ, so k3 = k2 exactly.
  // Adds x·0 of the new state to probe (NaN when x is not finite), as integrate does.
  OCP_INLINE void free_step(V* z, V h, V& probe) {
    const int n = 3 * robots;
    const V sixth = h / 6.0;
    for (int j = 0; j < robots; ++j) {
      begin_robot(j, z, h);
      const V vj = v[j], wj = w[j];
      const V px = z[n + 3 * j] + 0.0, py = z[n + 3 * j + 1] + 0.0;  // ψ at stages 2-4 and at the end
      // The full step computes the stage rates in rhs, whose penalty branches end the basic block,
      // so -ffp-contract (which fuses only within one block) leaves every rate a rounded product;
      // the barriers keep it from fusing them into the additions here.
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
