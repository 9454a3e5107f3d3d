#pragma once
// Where each component of a search vector q sits, for both methods: the one owner of the layout
// that the evaluators, the batch kernel's lanes, the search box and the parameter names read.
//   PMP (SPEC §3):    q = [ψ(0): n components (put on the unit sphere), q_T, special-mode values: m]
//   direct (SPEC §4): q = [node values: K per control component, component-major (m·K), q_T]
// Both integrate to t_lim = t⁺ + q_T.
#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

struct SearchLayout {
  Method method = Method::kDirect;
  int states = 0;    // n, the group's state size
  int controls = 0;  // m, the group's control size
  int nodes = 0;     // direct: K node values per control component (PMP: 0)

  // The layout of `method` on problem p (p.direct.node_count() for the direct method).
  static SearchLayout of(const Problem& p, Method method);

  int dimension() const { return method == Method::kPmp ? states + 1 + controls : controls * nodes + 1; }
  int time_index() const { return method == Method::kPmp ? states : controls * nodes; }  // q_T
  // PMP: ψ_i(0) before normalisation, and control component c's special-mode value.
  int costate_index(int i) const { return i; }
  int special_index(int c) const { return states + 1 + c; }
  // Direct: control component c's value at node k (the K values of one component are contiguous).
  int node_index(int c, int k) const { return c * nodes + k; }
};

inline SearchLayout SearchLayout::of(const Problem& p, Method method) {
  const bool direct = method == Method::kDirect;
  return {method, p.group.state_size(), p.group.control_size(), direct ? p.direct.node_count() : 0};
}

}  // namespace ocp_group
