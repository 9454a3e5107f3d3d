// Where the kernels keep their lane vectors. Included by lane_kernel.inc inside one instruction
// set's namespace.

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
