#pragma once
// The plain data a lane kernel reads. batch_kernel.cpp builds it once per evaluator; the kernels,
// compiled once per instruction set (lanes_*.cpp), read it. Only numbers and pointers, so those
// translation units include no library header whose inline code could be merged across instruction
// sets by the linker (and then run an AVX-512 copy on a machine without it).

namespace ocp_group::lanes {

// The models with a lane kernel: planar heading models, dx = v cos θ, dy = v sin θ, dθ = ω, where
// (v, ω) are linear in the two controls.
enum class HeadingModel : int { kDifferentialDrive, kUnicycle };
enum class Scheme : int { kPmp, kDirect };

// The same codes as EvaluationStatus.
enum LaneStatus : int { kEarlyStop = 0, kTimeLimit = 1, kNonFinite = 4 };

struct LaneProblem {
  HeadingModel model = HeadingModel::kDifferentialDrive;
  Scheme scheme = Scheme::kPmp;
  int robots = 0;
  int n = 0;          // state size, 3 per robot
  int m = 0;          // control size, 2 per robot
  // A search vector's layout (SearchLayout, search_layout.hpp): its length, where q_T sits, where
  // the PMP costates and special values begin; the direct node values of control component c are
  // q[c·nodes + k].
  int dimension = 0;
  int time_index = 0;
  int costate_begin = 0;  // PMP
  int special_begin = 0;  // PMP
  const double* x0 = nullptr;      // n
  const double* target = nullptr;  // n
  const double* lower = nullptr;   // m control bounds
  const double* upper = nullptr;
  int obstacles = 0;
  const double* obstacle = nullptr;  // x, y, r per obstacle
  double min_distance = 0.0;
  const double* max_speed = nullptr;  // per robot: the largest |v| the control bounds allow
  // The reach of the penalty terms over one step of at most the grid's longest step h (see
  // find_live_terms), squared: (r_o + m_j)² at [o·robots + j], (d + m_j + m_i)² at [j·robots + i],
  // with m_j = 1.5·h·max_speed[j] + 1e-9.
  const double* obstacle_reach2 = nullptr;
  const double* pair_reach2 = nullptr;
  double a = 0.0, b = 0.0;  // penalty weights in the costate equation
  double epsilon = 0.0;     // early stop Σδ < ε
  double epsilon0 = 0.0;    // special-mode band
  double t_plus = 0.0;      // t_lim = t_plus + q_T
  int nodes = 0;            // direct: K
  double node_dt = 0.0;     // direct: Δt
  // The RK4 step grid, the same for every vector until its own t_lim clamps the last step:
  // step k has length |grid[k]| and tests the early stop if grid[k] < 0 (or if it is the last).
  // One number per step, so that a lane's step costs one scalar load (a vector gather is slow).
  int steps = 0;
  const double* grid = nullptr;
  bool continuous_stop = false;  // stop_check_dt = 0: the crossing is interpolated
  bool exact_trig = true;        // carry (cos θ, sin θ) by angle addition
  bool small_turns = false;      // every turn within a step is at most 0.2 rad (rk4_dt·|ω|max)
  bool robot_steps = true;       // PMP, exact_trig: steps without live collision terms robot by robot
};

// What one evaluation ends with; the final z (x, then the two penalty integrals) goes to a buffer.
struct LaneOutcome {
  int status = 0;
  long steps = 0;
  double t_final = 0.0;
};

// Where a kernel gets its vectors and sends its results: vectors may be supplied as results come
// in (a walk's next step), and finish in any order. q must stay valid until its done() call.
struct LaneFeed {
  void* context = nullptr;
  // The next vector and its tag; false when none is ready now.
  bool (*next)(void* context, const double** q, int* tag) = nullptr;
  // A vector finished; final_state holds x (n), then the two penalty integrals.
  void (*done)(void* context, int tag, const LaneOutcome& outcome, const double* final_state) = nullptr;
};

}  // namespace ocp_group::lanes
