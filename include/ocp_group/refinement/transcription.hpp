#pragma once
// The group problem as a smooth NLP by multiple shooting (the refinement stage's transcription).
//
// Variables z = [X_0 … X_N (n each), U_0 … U_{N−1} (m each), t_f]: node states, one control per
// interval held constant over it, and the final time (time scaling: interval k lasts t_f·w_k, w_k = 1/N on the uniform grid).
// Each interval is integrated by `substeps` RK4 steps, with forward sensitivities to (X_k, U_k, t_f)
// computed from the models' Jacobians, so all first derivatives are exact for the discretisation.
//
//   soft: minimise t_f + a∫Σμ²(φ) + b∫Σμ²(χ)  (SPEC §2, with the targets reached exactly)
//   hard: minimise t_f subject to φ ≤ 0, χ ≤ 0 (with a margin) at every node and interval midpoint
// subject to the defects X_{k+1} − Φ(X_k, U_k, t_f) = 0, X_N = x_f, X_0 = x_0 and u within its bounds.
//
// The transcription holds a reference to the problem: the problem must outlive it.
#include <Eigen/Dense>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "ocp_group/problem/problem.hpp"
#include "ocp_group/problem/refine_settings.hpp"
#include "ocp_group/support/worker_pool.hpp"

namespace ocp_group {

struct StageBuffers;
struct AdjointBuffers;
struct HessianWork;
struct DifferenceSteps;
struct TapeUse;
struct RobotSensitivity;

// One sparse constraint-Jacobian entry (row, column), in the order values are written.
struct JacobianEntry {
  int row = 0;
  int col = 0;
};

// The order of the constraint rows g, the one owner of it for values, Jacobian and Hessian:
// defects (N·n), the terminal state (n), then in hard mode the points' rows at nodes 1…N−1 and at
// the N midpoints (points 0 … 2N−2 in that order), each point's constraints in increasing order
// (robot j's obstacle o at j·O + o, then the pairs; every one, or the settings' working set
// point_constraints), then one row per extra check point (settings().check_points, in their order).
struct ConstraintRows {
  int defects = 0;      // first defect row (0)
  int terminal = 0;     // first row of X_N = x_f
  int per_point = 0;    // the constraints a point can have: robots·obstacles + pairs
  int nodes = 0;        // first row of node 1
  int midpoints = 0;    // first row of interval 0's midpoint
  int extras = 0;       // row of check point 0
  int count = 0;        // all rows
  int intervals = 0;    // N
  std::vector<int> first;       // point p's rows are first[p] … first[p + 1] − 1 (2N entries)
  std::vector<int> constraint;  // the constraint of point row r at [r − nodes]
  int node_point(int k) const { return k - 1; }
  int midpoint_point(int k) const { return intervals - 1 + k; }
  int node_row(int k) const { return first[node_point(k)]; }
  int midpoint_row(int k) const { return first[midpoint_point(k)]; }
  int point_rows(int p) const { return first[p + 1] - first[p]; }
  std::span<const int> constraints_at(int p) const {
    return {constraint.data() + (first[p] - nodes), static_cast<std::size_t>(point_rows(p))};
  }
  int extra_row(int i) const { return extras + i; }
};

class ShootingTranscription {
 public:
  // Throws std::invalid_argument if the settings are invalid.
  ShootingTranscription(const Problem& problem, const TranscriptionSettings& settings);

  const Problem& problem() const { return problem_; }
  const TranscriptionSettings& settings() const { return settings_; }
  int intervals() const { return N_; }
  // The grid: uniform (settings' interval_fractions empty or all 1/N), or interval k lasting t_f·w_k.
  bool uniform() const { return settings_.interval_fractions.empty(); }
  double interval_share(int k) const { return uniform() ? 1.0 / N_ : settings_.interval_fractions[k]; }
  // ∂h/∂t_f of interval k's RK4 steps: w_k/substeps (uniform: 1/(N·substeps)).
  double step_share(int k) const;
  // The time of node k (0 … N) for final time t_f (uniform: t_f·k/N; the last node t_f exactly).
  double node_time(double t_f, int k) const;
  int variable_count() const { return (N_ + 1) * n_ + N_ * m_ + 1; }
  int constraint_count() const { return rows_.count; }
  // hard mode: (2N − 1)·(robots·obstacles + pairs) + the extra check points; soft: 0
  int inequality_count() const { return rows_.count - rows_.nodes; }
  const ConstraintRows& rows() const { return rows_; }

  int state_index(int k) const { return k * n_; }                    // X_k
  int control_index(int k) const { return (N_ + 1) * n_ + k * m_; }  // U_k
  int time_index() const { return variable_count() - 1; }            // t_f

  void bounds(Eigen::VectorXd& z_lower, Eigen::VectorXd& z_upper, Eigen::VectorXd& g_lower,
              Eigen::VectorXd& g_upper) const;
  const std::vector<JacobianEntry>& jacobian_structure() const { return structure_; }

  // Everything at one point z: objective, its gradient, constraints, Jacobian values (in the order
  // of jacobian_structure()). Any output may be null. Returns false if the integration produced a
  // non-finite number.
  bool evaluate(const Eigen::VectorXd& z, double* objective, Eigen::VectorXd* gradient, Eigen::VectorXd* g,
                std::vector<double>* jacobian) const;

  // The Hessian of the Lagrangian σ·f + λᵀg (lower triangle, entries unique): per interval, central
  // differences of the exact gradient of that interval's share of the Lagrangian with respect to its
  // own variables (X_k, U_k, t_f), the gradient by one adjoint sweep (its cost does not grow with
  // the number of variables, as forward sensitivities' does). Every other term is linear.
  const std::vector<JacobianEntry>& hessian_structure() const { return hessian_structure_; }
  // `stop` (may be null) is polled at every difference column: when true the rest of the Hessian is
  // left zero, for the caller to end the solve. The difference step of a variable is relative to
  // its own scale (hessian_steps), not to its absolute value, so it does not depend on the origin.
  void hessian(const Eigen::VectorXd& z, double sigma, const double* lambda, std::vector<double>& values,
               const StopRequest* stop = nullptr) const;

  // Keeps in the Hessian's structure only the robot pairs that come within d + reach of each other
  // at the nodes around an interval of z (the starting point), per interval: a pair out of reach has
  // no penalty or contact term, so its block is zero, and leaving it out spares the linear solver
  // the dense coupling of every robot with every other (the structure is fixed for a solve; should
  // a pair come closer during it, its block is simply missing from the Hessian, which then guides
  // the steps less well but leaves the gradients and the solution exact). Default: every pair.
  void couple_only_near(const Eigen::VectorXd& z, double reach);
  int coupled_pairs(int interval) const;  // the pairs kept in interval k's Hessian block

  // Intervals are integrated in parallel on `pool` (not owned; null: on the calling thread). The
  // results do not depend on the pool: every interval is computed alone and sums run in order.
  void use_pool(WorkerPool* pool) { pool_ = pool; }

  // The group state at fraction θ of interval k: `substeps` RK4 steps of θ·t_f·w_k/substeps from
  // X_k under U_k (the state at the check point θ), into x (n).
  void state_at(const Eigen::VectorXd& z, int k, double theta, Eigen::VectorXd& x) const;

  // The penalty integrals a∫Σμ²(φ) and b∫Σμ²(χ) of z's discretisation.
  void penalty_integrals(const Eigen::VectorXd& z, double* p_phi, double* p_chi) const;

 private:
  struct Work;  // per-call buffers
  void propagate(const Eigen::VectorXd& z, int k, Work& w, StageBuffers& b, bool sensitivities) const;
  int workers() const { return pool_ ? pool_->size() : 1; }
  void for_each_interval(const std::function<void(int interval, int worker)>& task) const;
  int local_size() const { return n_ + m_ + 1; }
  int local_to_global(int k, int c) const;  // interval k's local variable c → index in z
  // ∇ over interval k's local variables of σ·L_k − λ_kᵀΦ_k + the hard rows that depend on them, by
  // the discrete adjoint of the interval's RK4 steps (transcription_hessian.cpp).
  void local_lagrangian_gradient(const Eigen::VectorXd& z, int k, double sigma, const double* lambda,
                                 AdjointBuffers& b, Eigen::VectorXd& out, const TapeUse& tape) const;
  // Per robot of the interval whose tape `b` holds: itself and the robots it may touch (soft mode:
  // the partners whose pair term can be non-zero), the robots a Hessian column of it moves.
  void active_robots(const AdjointBuffers& b, std::vector<std::vector<int>>& active) const;
  // The same for interval k in hard mode: itself and the robots it shares a pair row with (at node
  // k, at the interval's midpoint or at one of its check points) whose multiplier is not zero, the
  // only terms through which its variables reach another robot's share of the Lagrangian gradient.
  void hard_partners(int k, const double* lambda, std::vector<std::vector<int>>& active) const;
  // Interval k's Hessian block H (local variables × local variables): t_f's column by full
  // sweeps, the robots' columns a group of robots at a time (group_columns; TapeUse).
  void hessian_block(const Eigen::VectorXd& z, int k, double sigma, const double* lambda, const DifferenceSteps& steps,
                     HessianWork& w, Eigen::MatrixXd& H, const StopRequest* stop) const;
  void group_columns(const Eigen::VectorXd& z, int k, double sigma, const double* lambda, const std::vector<int>& group,
                     HessianWork& w, Eigen::MatrixXd& H) const;
  double difference_step(const Eigen::VectorXd& z, int k, int c, const DifferenceSteps& steps) const;
  int robot_local(int j, int s) const;  // robot j's local variable s (its states, then controls; −1 past them)
  void build_hessian_structure();
  std::vector<int> local_owners() const;  // the robot of each local variable (−1: t_f)
  // The robots' states at fraction θ of interval k with their sensitivities to the interval's
  // parameters (as propagate's; no penalties), by `substeps` RK4 steps of θ·t_f·w_k/substeps.
  // Without penalties the robots do not couple: only robot ja and robot jb (if ≥ 0) are integrated
  // (both −1: every robot); the other entries of `out` are left as they were.
  void probe(const Eigen::VectorXd& z, int k, double theta, StageBuffers& b, bool sensitivities,
             std::vector<RobotSensitivity>& out, int ja = -1, int jb = -1) const;
  // out += ∇ over interval k's local variables of Σ λ_i·g_i over its extra check points; `moved`
  // not null: the points of the marked robots' constraints alone (the others do not move in a
  // Hessian column of those robots' variables, so both differences leave them out), each point's
  // share of ∂/∂t_f also added to t_robot[its moved robot].
  void add_check_point_gradient(const Eigen::VectorXd& z, int k, const double* lambda, StageBuffers& b,
                                std::vector<RobotSensitivity>& states, Eigen::VectorXd& out,
                                const std::vector<char>* moved, double* t_robot) const;

  const Problem& problem_;
  TranscriptionSettings settings_;
  int N_, n_, m_;
  ConstraintRows rows_;
  std::vector<double> node_share_;  // non-uniform grid: node k's time / t_f
  std::vector<std::vector<int>> checks_of_;  // per interval: its check points' indices
  std::vector<JacobianEntry> structure_;
  std::vector<JacobianEntry> hessian_structure_;
  std::vector<std::vector<int>> hessian_slots_;  // per interval: lower-triangle local (a ≥ b) → entry (−1: left out)
  std::vector<std::vector<char>> coupled_;        // per interval, R×R: the pair's block is kept (empty: all)
  WorkerPool* pool_ = nullptr;
};

}  // namespace ocp_group
