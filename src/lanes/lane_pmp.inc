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
