// Lane vectors and the few functions the kernels need on them. Included by lane_kernel.inc inside
// the namespace of one instruction set; GCC/Clang vector extensions, no library headers.

// Everything on the step's path is inlined into the one loop, so that lane vectors stay in registers.
#define OCP_INLINE inline __attribute__((always_inline))

constexpr int W = OCP_LANES;
typedef double V __attribute__((vector_size(8 * OCP_LANES)));
typedef long long L __attribute__((vector_size(8 * OCP_LANES)));

OCP_INLINE V splat(double x) { return V{} + x; }
OCP_INLINE V iota() {
  V r;
  for (int l = 0; l < W; ++l) r[l] = l;
  return r;
}
template <class Mask>
OCP_INLINE V select(Mask m, V a, V b);
// Lane l of v, and v with lane l replaced: through a copy, so that v itself can stay in a register.
OCP_INLINE double get(V v, int l) {
  double a[W];
  __builtin_memcpy(a, &v, sizeof v);
  return a[l];
}
OCP_INLINE V put(V v, int l, double x) { return select(iota() == static_cast<double>(l), splat(x), v); }
template <class Mask>
OCP_INLINE V select(Mask m, V a, V b) { return m ? a : b; }
// Whether any lane of a comparison result is set: one test instruction.
template <class Mask>
OCP_INLINE bool any(Mask m) {
  const L bits = (L)m;
#if OCP_LANES == 8
  return _mm512_test_epi64_mask((__m512i)bits, (__m512i)bits) != 0;
#elif OCP_LANES == 4
  return _mm256_movemask_pd((__m256d)bits) != 0;
#else
  return _mm_movemask_pd((__m128d)bits) != 0;
#endif
}

// x, through an empty asm: the compiler cannot see through it, so a product passed here is rounded
// and not fused (-ffp-contract) into the addition that uses it. Used where a second copy of some
// arithmetic must round exactly as the first one does (PmpLanes::robot_steps).
OCP_INLINE V rounded(V x) {
#if OCP_LANES == 8
  asm("" : "+v"(x));
#else
  asm("" : "+x"(x));
#endif
  return x;
}

OCP_INLINE V vsqrt(V x) {
  V r;
  for (int l = 0; l < W; ++l) r[l] = __builtin_sqrt(x[l]);  // -fno-math-errno: one instruction
  return r;
}

// floor x for |x| < 2^51 (NaN stays NaN), in vector arithmetic: round to nearest, step down if above.
OCP_INLINE V vfloor(V x) {
  constexpr double kShifter = 0x1.8p52;
  const V r = (x + kShifter) - kShifter;
  return select(r > x, r - 1.0, r);
}

// sin x and cos x to about one ulp for |x| < 2^19 (Cody–Waite reduction by π/2 in three parts,
// then the Taylor series to x¹⁷ and x¹⁸ on |r| ≤ π/4, whose first omitted terms are below 1e-19).
OCP_INLINE void vsincos(V x, V& sin_out, V& cos_out) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kShifter = 0x1.8p52;  // adding it rounds to an integer, kept in the low bits
  constexpr double kP1 = 1.57079632673412561417e+00;  // π/2 = P1 + P2 + P3, P1 and P2 with 33 bits
  constexpr double kP2 = 6.07710050630396597660e-11;
  constexpr double kP3 = 2.02226624879595063154e-21;
  const V shifted = x * kTwoOverPi + kShifter;
  const L quadrant = (L)shifted & 3;
  const V q = shifted - kShifter;
  const V r = ((x - q * kP1) - q * kP2) - q * kP3;
  const V z = r * r;
  constexpr double s3 = -1.0 / 6, s5 = 1.0 / 120, s7 = -1.0 / 5040, s9 = 1.0 / 362880, s11 = -1.0 / 39916800,
                   s13 = 1.0 / 6227020800, s15 = -1.0 / 1307674368000, s17 = 1.0 / 355687428096000;
  constexpr double c4 = 1.0 / 24, c6 = -1.0 / 720, c8 = 1.0 / 40320, c10 = -1.0 / 3628800, c12 = 1.0 / 479001600,
                   c14 = -1.0 / 87178291200, c16 = 1.0 / 20922789888000, c18 = -1.0 / 6402373705728000;
  const V ps = s3 + z * (s5 + z * (s7 + z * (s9 + z * (s11 + z * (s13 + z * (s15 + z * s17))))));
  const V pc = c4 + z * (c6 + z * (c8 + z * (c10 + z * (c12 + z * (c14 + z * (c16 + z * c18))))));
  const V s = r + (r * z) * ps;
  const V c = (1.0 - 0.5 * z) + (z * z) * pc;
  const auto swap = (quadrant & 1) != 0;
  const auto sin_negative = (quadrant & 2) != 0;
  const auto cos_negative = ((quadrant + 1) & 2) != 0;
  const V s1 = select(swap, c, s), c1 = select(swap, s, c);
  sin_out = select(sin_negative, -s1, s1);
  cos_out = select(cos_negative, -c1, c1);
}

// sin x and cos x for |x| ≤ 0.2 (a turn within one step): the Taylor series to x¹¹ and x¹², whose
// first omitted terms are below 2e-19.
OCP_INLINE void vsincos_small(V x, V& sin_out, V& cos_out) {
  constexpr double s3 = -1.0 / 6, s5 = 1.0 / 120, s7 = -1.0 / 5040, s9 = 1.0 / 362880, s11 = -1.0 / 39916800;
  constexpr double c4 = 1.0 / 24, c6 = -1.0 / 720, c8 = 1.0 / 40320, c10 = -1.0 / 3628800, c12 = 1.0 / 479001600;
  const V z = x * x;
  sin_out = x + (x * z) * (s3 + z * (s5 + z * (s7 + z * (s9 + z * s11))));
  cos_out = (1.0 - 0.5 * z) + (z * z) * (c4 + z * (c6 + z * (c8 + z * (c10 + z * c12))));
}
