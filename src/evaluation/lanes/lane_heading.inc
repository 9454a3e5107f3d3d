// The heading models' share of the kernels: (v, ω) from the controls, the switching functions,
// and the trigonometry of a turn. Included by lane_kernel.inc inside one instruction set's namespace.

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
