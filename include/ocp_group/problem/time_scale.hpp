#pragma once
// Time scales from the layout alone, so that a problem file that gives only robots, obstacles and
// weights gets search settings of the right size (t⁺, Δt, time-shift and node bounds) for any
// distances and control bounds. The paper's settings are what these rules give for its problem.
#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

// One robot's straight-run time: distance over the largest planar speed the controls give at the
// initial state, or, where that speed is 0 (an acceleration-controlled robot at rest),
// 2·√(distance / acceleration), the bang-bang time of a point mass. 0 for a robot that need not
// move (or whose controls move it nowhere).
double robot_travel_time(const Robot& robot);

// The longest of the robots' straight-run times (robot_travel_time); 1 if no robot moves.
double layout_travel_time(const Group& group);

// Sets pmp.{t_plus, time shift bounds} and direct.{t_plus, dt, node bounds, time shift bounds}
// from layout_travel_time (T): direct t⁺ = 1.75·T, Δt = t⁺/10, shifts ±0.32·t⁺, nodes the control
// box widened to twice its half width; PMP t⁺ = 2.5·T, shifts [−0.57·t⁺, 0.29·t⁺].
void apply_layout_time_scale(Problem& problem);

}  // namespace ocp_group
