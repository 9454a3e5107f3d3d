#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

CostValue weighted_cost(const CostSettings& w, double t_f, double sum_delta, double p_phi, double p_chi) {
  CostValue v;
  v.p_phi = p_phi;
  v.p_chi = p_chi;
  v.F = w.c * sum_delta + p_phi + p_chi;
  v.J = t_f + v.F;
  return v;
}


}  // namespace ocp_group
