#pragma once
// Scale and translation invariance: a layout far from the origin (its centre further from (0, 0)
// than the layout is wide) is solved in coordinates relative to its centre, so that finite-difference
// steps, tolerances and rounding see the problem's own lengths, not where the user put the origin.
// Every state equation here is translation invariant (positions enter only through φ, χ and δ,
// which are differences), so the shifted problem is the same problem.
#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

struct LayoutShift {
  double x = 0.0, y = 0.0;  // the solve's origin in the user's coordinates
  bool any() const { return x != 0.0 || y != 0.0; }
};

// Zero unless the origin lies outside the layout (the bounding box of starts, targets and
// obstacles); else the box's centre rounded to a multiple of a power of two near the box's size,
// so that the shift itself is exact in floating point.
LayoutShift layout_shift(const Problem& problem);

// The problem with every position (starts, targets, obstacle centres) less the shift; its group's
// origin() is the shift, so that what it describes is in the user's coordinates.
Problem shifted_problem(const Problem& problem, const LayoutShift& shift);

// Rows [t, x, …] back in the user's coordinates: the shift added to every robot's position.
void unshift_rows(const Group& group, const LayoutShift& shift, Trajectory& trajectory);

}  // namespace ocp_group
