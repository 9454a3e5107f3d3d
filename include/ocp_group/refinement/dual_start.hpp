#pragma once
// The dual half of a warm start: IPOPT's multipliers at a solution of one grid, carried to the next
// solve of the hard stages (a finer grid, more check points, a larger margin).
//
// Without them IPOPT starts every bound multiplier at 1 and the constraint multipliers at a
// least-squares estimate, however close the primal point is: the paper's problem took 99 iterations
// on its refined mesh and 41 for the margin's solve from the solution of the grid before.
#include <Eigen/Dense>

#include "ocp_group/refinement/nlp_solver.hpp"

namespace ocp_group {

// The multipliers of solution `duals` on grid `coarse`, mapped onto `fine`, whose nodes include
// every node of the coarse grid (the same grid, intervals split, or a uniform grid a multiple as
// fine) and whose mode is the same:
// - a defect's multiplier is the costate at the interval's end node (von Stryk–Bulirsch), so a new
//   node's is interpolated between those of the coarse interval's ends;
// - a control bound's multiplier is ∂J/∂U_k, proportional to the interval's length: it is shared
//   out over the interval's parts;
// - a node's or a midpoint's constraint multiplier approximates a measure on the contact arcs: its
//   density (multiplier over the time the point stands for) is taken from the coarse point nearest
//   in time, of the same constraint;
// - a check point at the same time and of the same constraint keeps its multiplier; a new one starts
//   at 0.
// Returns empty duals (fits() false) when the grids or the sizes do not match.
NlpDuals prolong_duals(const ShootingTranscription& coarse, const NlpDuals& duals, const ShootingTranscription& fine);

}  // namespace ocp_group
