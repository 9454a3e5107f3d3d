// The transcription's Lagrangian Hessian: central differences, per interval, of the gradient of the
// interval's share of the Lagrangian, that gradient computed by the discrete adjoint of RK4.
//
// One interval: x⁰ = X_k; substep i: ξ_s = xⁱ + c_s·h·k_{s−1}, k_s = f(ξ_s, U_k) (s = 0…3,
// c = 0, ½, ½, 1), xⁱ⁺¹ = xⁱ + h/6·Σ w_s k_s (w = 1, 2, 2, 1); soft: L += σ·Σ (w_s/6)·h·P(ξ_s); the
// defect rows give −λ_kᵀ x^S, hard rows λᵀg at x^{S/2} and at X_k. h = t_f/(N·S).
// The reverse sweep carries x̄, k̄_s, ξ̄_s back through those assignments in the opposite order.
#include <algorithm>
#include <cmath>

#include "ocp_group/refinement/transcription.hpp"
#include "transcription_buffers.hpp"

namespace ocp_group {

// One thread's forward tape and adjoint vectors for one interval.
struct AdjointBuffers {
  std::vector<Eigen::VectorXd> x;      // xⁱ, i = 0…S
  std::vector<Eigen::VectorXd> xi, k;  // ξ_s and k_s of substep i at [4i + s]
  std::vector<Eigen::VectorXd> grad;   // ∇P(ξ_s) (soft)
  std::vector<double> P;               // P(ξ_s) (soft)
  // A replay's share of P(ξ_s) and of ∂/∂t_f per moved robot (its terms, its partners' dot
  // products), at [t·R + j] and [j]: each moved robot's Hessian entry of t_f as its own sweep's.
  std::vector<double> P_robot, t_robot;
  Eigen::VectorXd x_bar, sub_bar, xi_bar, u_bar;
  std::vector<Eigen::VectorXd> k_bar;  // 4 stages
  // Every robot's k_s, A_s, B_s of a recorded run, at [(4i + s)·R + j]: a run in which only one
  // robot's inputs moved (a Hessian column of its variables) recomputes that robot's model calls only.
  std::vector<Eigen::VectorXd> k_tape;
  std::vector<Eigen::MatrixXd> A_tape, B_tape;
  Eigen::MatrixXd A, B;
  StageBuffers probe;                       // the extra check points' integrations
  std::vector<RobotSensitivity> probe_states;
  AdjointBuffers(int n, int m, int substeps, int robots)
      : x(substeps + 1, Eigen::VectorXd(n)), xi(4 * substeps, Eigen::VectorXd(n)), k(4 * substeps, Eigen::VectorXd(n)),
        grad(4 * substeps, Eigen::VectorXd(n)), P(4 * substeps, 0.0),
        P_robot(4 * substeps * robots, 0.0), t_robot(robots, 0.0), x_bar(n), sub_bar(n), xi_bar(n), u_bar(m),
        k_bar(4, Eigen::VectorXd(n)), k_tape(4 * substeps * robots), A_tape(4 * substeps * robots),
        B_tape(4 * substeps * robots), probe(robots, n) {}
};

// Which model calls a local gradient makes: all (kAll), all and taped (kRecord), or only the moved
// robots', the others' from the tape (kReplay).
//
// A replay names the robots whose (X_k, U_k) moved (`moved`) and, for each robot, the robots a
// column of it can move (`partners[j]`: itself and the partners of its pairs that come near contact
// in the interval). The dynamics are robot by robot, so moving one robot's variables moves only its
// own stage states; every other robot's share of the gradient changes only through a pair term with
// it. The sweep computes only the moved robots' terms and their partners' (`active`): what it leaves
// out is the same in the +step and −step sweeps and cancels from their difference. The partners are
// those of the pair penalties that come near contact (soft mode) or of the pair rows the interval has
// (hard mode: a row couples two robots through its multiplier, whatever the distance).
//
// Robots that share no partner move disjoint rows of the gradient (but for t_f's), so one pair of
// sweeps gives a column of each of them at once (the Hessian's columns grouped as by Curtis, Powell
// and Reid): an interval whose robots are far apart pays five pairs of sweeps, not five per robot.
struct TapeUse {
  enum Mode { kAll, kRecord, kReplay } mode = kAll;
  const std::vector<char>* moved = nullptr;                 // kReplay: per robot, whether it moved
  const std::vector<int>* moved_list = nullptr;             // kReplay: those robots
  const std::vector<std::vector<int>>* partners = nullptr;  // kReplay: per robot, itself and its partners
  const std::vector<int>* active = nullptr;                 // kReplay: the moved robots' partners together
  bool computes(int j) const { return mode != kReplay || (*moved)[j]; }
};

namespace {

// out += ∇_x of one point's hard rows Σ λ·(‖p_j − o‖² − r²) and Σ λ·(‖p_j − p_l‖² − d²) at the
// group state x; row i checks constraint constraints[i] (ConstraintRows' numbering), multiplier λ[i].
void add_point_rows_gradient(const Group& g, const double* x, const double* lambda, std::span<const int> constraints,
                             double* out) {
  const auto ix = [&](int j) { return g.state_offset(j) + g.robot(j).model->position_x_index(); };
  const auto iy = [&](int j) { return g.state_offset(j) + g.robot(j).model->position_y_index(); };
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const Group::PhaseConstraint pc = g.phase_constraint(constraints[i]);
    if (!pc.is_pair()) {
      const int j = pc.robot;
      const double l = lambda[i];
      out[ix(j)] += l * 2.0 * (x[ix(j)] - g.obstacles()[pc.obstacle].x);
      out[iy(j)] += l * 2.0 * (x[iy(j)] - g.obstacles()[pc.obstacle].y);
      continue;
    }
    const int j = pc.robot, l = pc.other;
    const double lam = lambda[i];
    const double ex = x[ix(j)] - x[ix(l)], ey = x[iy(j)] - x[iy(l)];
    out[ix(j)] += lam * 2.0 * ex;
    out[iy(j)] += lam * 2.0 * ey;
    out[ix(l)] -= lam * 2.0 * ex;
    out[iy(l)] -= lam * 2.0 * ey;
  }
}

}  // namespace

int ShootingTranscription::local_to_global(int k, int c) const {
  if (c < n_) return state_index(k) + c;
  if (c < n_ + m_) return control_index(k) + c - n_;
  return time_index();
}

namespace {

// RK4's stage nodes c_s and weights w_s.
constexpr double kStageC[4] = {0.0, 0.5, 0.5, 1.0};
constexpr double kStageW[4] = {1.0, 2.0, 2.0, 1.0};

// What one interval's forward and reverse sweeps share.
struct IntervalSweep {
  const Group& g;
  int R, S;           // robots, substeps
  bool soft;
  double dh, h;       // ∂h/∂t_f and the RK4 step
  double a, bw;       // the penalty weights
  const double* u;    // U_k
  const TapeUse& tape;
};

// Forward: the interval's substeps from b.x[0], taped.
void forward_sweep(const IntervalSweep& p, AdjointBuffers& b) {
  const Group& g = p.g;
  const double h = p.h;
  for (int i = 0; i < p.S; ++i) {
    b.x[i + 1] = b.x[i];
    for (int s = 0; s < 4; ++s) {
      const int t = 4 * i + s;
      b.xi[t] = b.x[i];
      if (s > 0) b.xi[t] += kStageC[s] * h * b.k[t - 1];
      for (int j = 0; j < p.R; ++j) {
        const RobotModel& model = *g.robot(j).model;
        const int off = g.state_offset(j), nj = model.state_size(), slot = t * p.R + j;
        if (p.tape.computes(j)) {
          model.dynamics(b.xi[t].data() + off, p.u + g.control_offset(j), b.k[t].data() + off);
          if (p.tape.mode == TapeUse::kRecord) b.k_tape[slot] = b.k[t].segment(off, nj);
        } else {
          b.k[t].segment(off, nj) = b.k_tape[slot];
        }
      }
      if (p.soft) {
        double obs = 0.0, col = 0.0;
        b.grad[t].setZero();
        if (p.tape.mode == TapeUse::kReplay) {  // each moved robot's terms, its P apart (reverse_sweep)
          for (const int j : *p.tape.moved_list) {
            g.robot_penalties(j, (*p.tape.partners)[j], b.xi[t].data(), p.a, p.bw, b.grad[t].data(), &obs, &col);
            b.P_robot[t * p.R + j] = p.a * obs + p.bw * col;
          }
        } else {
          g.penalties(b.xi[t].data(), p.a, p.bw, b.grad[t].data(), &obs, &col);
          b.P[t] = p.a * obs + p.bw * col;
        }
      }
      b.x[i + 1] += (h / 6.0) * kStageW[s] * b.k[t];
    }
  }
}

// x·y over the state blocks of `robots` only (all of them when the sweep runs for every robot).
double robots_dot(const IntervalSweep& p, const std::vector<int>& robots, const Eigen::VectorXd& x,
                  const Eigen::VectorXd& y) {
  if (!p.tape.active) return x.dot(y);
  double sum = 0.0;
  for (int j : robots) {
    const int off = p.g.state_offset(j), nj = p.g.robot(j).model->state_size();
    sum += x.segment(off, nj).dot(y.segment(off, nj));
  }
  return sum;
}

// Stage t = 4i + s's dynamics k_s = f(ξ_s, u) in reverse: ξ̄ += Aᵀk̄, ū += Bᵀk̄, robot by robot.
void reverse_dynamics(const IntervalSweep& p, const std::vector<int>& robots, int t, int s, AdjointBuffers& b) {
  const Group& g = p.g;
  for (int j : robots) {
    const RobotModel& model = *g.robot(j).model;
    const int off = g.state_offset(j), nj = model.state_size(), cu = g.control_offset(j), mj = model.control_size();
    const int slot = t * p.R + j;
    if (p.tape.computes(j)) {
      model.jacobians(b.xi[t].data() + off, p.u + cu, b.A, b.B);
      if (p.tape.mode == TapeUse::kRecord) {
        b.A_tape[slot] = b.A;
        b.B_tape[slot] = b.B;
      }
    }
    const Eigen::MatrixXd& A = p.tape.computes(j) ? b.A : b.A_tape[slot];
    const Eigen::MatrixXd& B = p.tape.computes(j) ? b.B : b.B_tape[slot];
    // Aᵀk̄ and Bᵀk̄ as plain loops: a general matrix-vector product's dispatch costs more than the
    // few multiply-adds of one robot's blocks (the sum runs in the same order).
    const double* kb = b.k_bar[s].data() + off;
    for (int c = 0; c < nj; ++c) {
      double sum = A(0, c) * kb[0];
      for (int r = 1; r < nj; ++r) sum += A(r, c) * kb[r];
      b.xi_bar[off + c] += sum;
    }
    for (int c = 0; c < mj; ++c) {
      double sum = B(0, c) * kb[0];
      for (int r = 1; r < nj; ++r) sum += B(r, c) * kb[r];
      b.u_bar[cu + c] += sum;
    }
  }
}

// Reverse, from x̄ = ∂/∂x^S in b.x_bar back to x̄ = ∂/∂X_k, with ū in b.u_bar; returns h̄ (a
// replay: 0, and each moved robot's own share of it in b.t_robot).
// midpoint_lambda: the multipliers of the interval's midpoint rows (hard mode), which check
// midpoint_constraints.
double reverse_sweep(const IntervalSweep& p, double sigma, const double* midpoint_lambda,
                     std::span<const int> midpoint_constraints, AdjointBuffers& b) {
  const Group& g = p.g;
  const int S = p.S;
  const double h = p.h;
  b.u_bar.setZero();
  double h_bar = 0.0;
  const bool replay = p.tape.mode == TapeUse::kReplay;
  if (replay)
    for (const int j : *p.tape.moved_list) b.t_robot[j] = 0.0;
  // The robots the reverse sweep runs for, and x̄·k over their state blocks only.
  std::vector<int> all_robots;
  if (!p.tape.active) {
    all_robots.resize(p.R);
    for (int j = 0; j < p.R; ++j) all_robots[j] = j;
  }
  const std::vector<int>& robots = p.tape.active ? *p.tape.active : all_robots;
  for (int i = S - 1; i >= 0; --i) {
    if (!p.soft && i + 1 == S / 2) {
      // The midpoint rows λ·(‖p − o‖² − r²) and λ·(‖p_j − p_l‖² − d²) at x^{S/2}.
      add_point_rows_gradient(g, b.x[S / 2].data(), midpoint_lambda, midpoint_constraints, b.x_bar.data());
    }
    // xⁱ⁺¹ = xⁱ + h/6·Σ w_s k_s
    b.sub_bar = b.x_bar;
    for (int s = 0; s < 4; ++s) {
      b.k_bar[s] = (h / 6.0) * kStageW[s] * b.x_bar;
      if (!replay)
        h_bar += kStageW[s] / 6.0 * robots_dot(p, robots, b.x_bar, b.k[4 * i + s]);
      else
        for (const int j : *p.tape.moved_list)
          b.t_robot[j] += kStageW[s] / 6.0 * robots_dot(p, (*p.tape.partners)[j], b.x_bar, b.k[4 * i + s]);
    }
    for (int s = 3; s >= 0; --s) {
      const int t = 4 * i + s;
      if (p.soft) {
        b.xi_bar = (sigma * kStageW[s] / 6.0 * h) * b.grad[t];
        if (!replay)
          h_bar += sigma * kStageW[s] / 6.0 * b.P[t];
        else
          for (const int j : *p.tape.moved_list) b.t_robot[j] += sigma * kStageW[s] / 6.0 * b.P_robot[t * p.R + j];
      } else {
        b.xi_bar.setZero();
      }
      // k_s = f(ξ_s, u): ξ̄ += Aᵀk̄, ū += Bᵀk̄, robot by robot.
      reverse_dynamics(p, robots, t, s, b);
      // ξ_s = xⁱ + c_s·h·k_{s−1}
      b.sub_bar += b.xi_bar;
      if (s > 0) {
        b.k_bar[s - 1] += (kStageC[s] * h) * b.xi_bar;
        if (!replay)
          h_bar += kStageC[s] * robots_dot(p, robots, b.xi_bar, b.k[t - 1]);
        else
          for (const int j : *p.tape.moved_list)
            b.t_robot[j] += kStageC[s] * robots_dot(p, (*p.tape.partners)[j], b.xi_bar, b.k[t - 1]);
      }
    }
    b.x_bar = b.sub_bar;
  }
  return h_bar;
}

}  // namespace

void ShootingTranscription::local_lagrangian_gradient(const Eigen::VectorXd& z, int k, double sigma,
                                                      const double* lambda, AdjointBuffers& b,
                                                      Eigen::VectorXd& out, const TapeUse& tape) const {
  const Group& g = problem_.group;
  const bool soft = settings_.mode == ConstraintMode::kSoft;
  const double dh = step_share(k), h = z[time_index()] * dh;
  const IntervalSweep sweep{g, g.robot_count(), settings_.substeps, soft, dh, h, problem_.cost.a, problem_.cost.b,
                            z.data() + control_index(k), tape};

  // Forward: the interval's substeps, taped.
  b.x[0] = z.segment(state_index(k), n_);
  forward_sweep(sweep, b);

  // Reverse. x̄ starts as ∂/∂x^S of −λ_kᵀ x^S.
  for (int i = 0; i < n_; ++i) b.x_bar[i] = -lambda[k * n_ + i];
  const double h_bar = soft ? reverse_sweep(sweep, sigma, nullptr, {}, b)
                            : reverse_sweep(sweep, sigma, lambda + rows_.midpoint_row(k),
                                            rows_.constraints_at(rows_.midpoint_point(k)), b);
  out.resize(local_size());
  out.head(n_) = b.x_bar;
  out.segment(n_, m_) = b.u_bar;
  out[n_ + m_] = h_bar * dh;
  const bool replay = tape.mode == TapeUse::kReplay;
  if (replay)
    for (const int j : *tape.moved_list) b.t_robot[j] *= dh;
  if (soft) return;
  // Node rows of node k (interior nodes only): functions of X_k.
  if (k >= 1 && k <= N_ - 1)
    add_point_rows_gradient(g, z.data() + state_index(k), lambda + rows_.node_row(k),
                            rows_.constraints_at(rows_.node_point(k)), out.data());
  add_check_point_gradient(z, k, lambda, b.probe, b.probe_states, out, replay ? tape.moved : nullptr,
                           replay ? b.t_robot.data() : nullptr);
}

void ShootingTranscription::add_check_point_gradient(const Eigen::VectorXd& z, int k, const double* lambda,
                                                     StageBuffers& buf, std::vector<RobotSensitivity>& states,
                                                     Eigen::VectorXd& out, const std::vector<char>* moved,
                                                     double* t_robot) const {
  const Group& g = problem_.group;
  const std::vector<CheckPoint>& points = settings_.check_points;
  for (int i : checks_of_[k]) {
    const CheckPoint& cp = points[i];
    const Group::PhaseConstraint pc = g.phase_constraint(cp.constraint);
    const int ja = pc.robot, jb = pc.other;
    if (moved && !(*moved)[ja] && !(jb >= 0 && (*moved)[jb])) continue;  // unmoved: the same in both differences
    probe(z, k, cp.fraction, buf, true, states, ja, jb);
    const double lam = lambda[rows_.extra_row(i)];
    const int owner = moved && (*moved)[ja] ? ja : jb;  // the moved robot whose t_f entry this is
    // λ·∂g/∂(p_x, p_y) of robot j through its sensitivities to the interval's parameters.
    auto add = [&](int j, double gx, double gy) {
      const RobotModel& model = *g.robot(j).model;
      const int nj = model.state_size(), mj = model.control_size();
      const Eigen::RowVectorXd d =
          lam * (gx * states[j].D.row(model.position_x_index()) + gy * states[j].D.row(model.position_y_index()));
      out.segment(g.state_offset(j), nj) += d.head(nj).transpose();
      out.segment(n_ + g.control_offset(j), mj) += d.segment(nj, mj).transpose();
      out[n_ + m_] += d[nj + mj];
      if (t_robot) t_robot[owner] += d[nj + mj];
    };
    auto position = [&](int j) {
      const RobotModel& model = *g.robot(j).model;
      return Eigen::Vector2d(states[j].x[model.position_x_index()], states[j].x[model.position_y_index()]);
    };
    if (!pc.is_pair()) {
      const CircularObstacle& o = g.obstacles()[pc.obstacle];
      const Eigen::Vector2d p = position(ja);
      add(ja, 2.0 * (p.x() - o.x), 2.0 * (p.y() - o.y));
    } else {
      const Eigen::Vector2d e = position(ja) - position(jb);
      add(ja, 2.0 * e.x(), 2.0 * e.y());
      add(jb, -2.0 * e.x(), -2.0 * e.y());
    }
  }
}

void ShootingTranscription::active_robots(const AdjointBuffers& b, std::vector<std::vector<int>>& active) const {
  const Group& g = problem_.group;
  const int R = g.robot_count();
  for (int j = 0; j < R; ++j) active[j].assign(1, j);
  if (g.pairs().empty()) return;
  // A pair is a partner when its χ = d² − ‖p_j − p_l‖² comes within 1 % of d² of activity at any
  // stage state of the recorded sweep: the Hessian's steps (1e-6 relative) move no position that far.
  const double d2 = g.min_distance() * g.min_distance(), near = -0.01 * d2;
  const auto px = [&](const Eigen::VectorXd& x, int j) { return x[g.state_offset(j) + g.robot(j).model->position_x_index()]; };
  const auto py = [&](const Eigen::VectorXd& x, int j) { return x[g.state_offset(j) + g.robot(j).model->position_y_index()]; };
  for (const auto& [j, l] : g.pairs()) {
    bool close = false;
    for (const Eigen::VectorXd& xi : b.xi) {
      const double dx = px(xi, j) - px(xi, l), dy = py(xi, j) - py(xi, l);
      if (d2 - dx * dx - dy * dy > near) {
        close = true;
        break;
      }
    }
    if (!close) continue;
    active[j].push_back(l);
    active[l].push_back(j);
  }
}

void ShootingTranscription::hard_partners(int k, const double* lambda, std::vector<std::vector<int>>& active) const {
  const Group& g = problem_.group;
  const int R = g.robot_count();
  for (int j = 0; j < R; ++j) active[j].assign(1, j);
  // Row `row` checks constraint c; a zero multiplier adds nothing to any gradient.
  const auto add = [&](int row, int c) {
    const Group::PhaseConstraint pc = g.phase_constraint(c);
    if (!pc.is_pair() || lambda[row] == 0.0) return;
    for (const auto& [a, b] : {std::pair{pc.robot, pc.other}, std::pair{pc.other, pc.robot}})
      if (std::find(active[a].begin(), active[a].end(), b) == active[a].end()) active[a].push_back(b);
  };
  const auto add_point = [&](int point) {
    const std::span<const int> at = rows_.constraints_at(point);
    for (std::size_t i = 0; i < at.size(); ++i) add(rows_.first[point] + static_cast<int>(i), at[i]);
  };
  if (k >= 1 && k <= N_ - 1) add_point(rows_.node_point(k));
  add_point(rows_.midpoint_point(k));
  for (const int i : checks_of_[k]) add(rows_.extra_row(i), settings_.check_points[i].constraint);
}

// The robot a local variable of an interval belongs to (−1 for t_f, which moves every robot).
std::vector<int> ShootingTranscription::local_owners() const {
  const Group& g = problem_.group;
  std::vector<int> owner(local_size(), -1);
  for (int j = 0; j < g.robot_count(); ++j) {
    for (int c = 0; c < g.robot(j).model->state_size(); ++c) owner[g.state_offset(j) + c] = j;
    for (int c = 0; c < g.robot(j).model->control_size(); ++c) owner[n_ + g.control_offset(j) + c] = j;
  }
  return owner;
}

void ShootingTranscription::couple_only_near(const Eigen::VectorXd& z, double reach) {
  const Group& g = problem_.group;
  const int R = g.robot_count();
  const double within = g.min_distance() + reach;
  coupled_.assign(N_, std::vector<char>(static_cast<std::size_t>(R) * R, 0));
  const auto pos = [&](int node, int j, int c) {
    const RobotModel& m = *g.robot(j).model;
    return z[state_index(node) + g.state_offset(j) + (c == 0 ? m.position_x_index() : m.position_y_index())];
  };
  for (int k = 0; k < N_; ++k)
    for (const auto& [j, l] : g.pairs()) {
      bool near = false;
      for (int node = std::max(0, k - 1); node <= std::min(N_, k + 2) && !near; ++node)
        near = std::hypot(pos(node, j, 0) - pos(node, l, 0), pos(node, j, 1) - pos(node, l, 1)) < within;
      coupled_[k][j * R + l] = coupled_[k][l * R + j] = near;
    }
  build_hessian_structure();
}

int ShootingTranscription::coupled_pairs(int k) const {
  if (coupled_.empty()) return static_cast<int>(problem_.group.pairs().size());
  int count = 0;
  const int R = problem_.group.robot_count();
  for (int j = 0; j < R; ++j)
    for (int l = j + 1; l < R; ++l) count += coupled_[k][j * R + l];
  return count;
}

void ShootingTranscription::build_hessian_structure() {
  const int P = local_size(), R = problem_.group.robot_count();
  const std::vector<int> owner = local_owners();
  // An entry of two robots' variables is kept where the pair is coupled in that interval; their
  // own blocks and t_f's row always are.
  const auto kept = [&](int k, int a, int b) {
    const int ja = owner[a], jb = owner[b];
    return coupled_.empty() || ja < 0 || jb < 0 || ja == jb || coupled_[k][ja * R + jb];
  };
  std::vector<std::pair<int, int>> all;
  for (int k = 0; k < N_; ++k)
    for (int a = 0; a < P; ++a)
      for (int b = 0; b <= a; ++b) {
        if (!kept(k, a, b)) continue;
        const int r = local_to_global(k, a), c = local_to_global(k, b);
        all.emplace_back(std::max(r, c), std::min(r, c));
      }
  std::vector<std::pair<int, int>> unique = all;
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  hessian_structure_.clear();
  for (const auto& [r, c] : unique) hessian_structure_.push_back({r, c});
  hessian_slots_.assign(N_, {});
  std::size_t at = 0;
  for (int k = 0; k < N_; ++k)
    for (int a = 0; a < P; ++a)
      for (int b = 0; b <= a; ++b)
        hessian_slots_[k].push_back(kept(k, a, b) ? static_cast<int>(std::lower_bound(unique.begin(), unique.end(),
                                                                                      all[at++]) - unique.begin())
                                                  : -1);
}

namespace {

// The scale of each local variable [X_k (n), U_k (m), t_f] its difference step is relative to: a
// position the layout's size, another state its travel (at least 1: a heading's radian), a control
// half its box, t_f itself; with the variable's distance from its start (or its box's centre) where
// that is larger. Translating or scaling the layout moves every step with it.
Eigen::VectorXd difference_scales(const Group& g, int n, int m) {
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n + m + 1);
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  const Eigen::VectorXd x0 = g.initial_state(), xf = g.target_state();
  for (int j = 0; j < g.robot_count(); ++j) {
    const RobotModel& model = *g.robot(j).model;
    const int ix = g.state_offset(j) + model.position_x_index(), iy = g.state_offset(j) + model.position_y_index();
    lo_x = std::min({lo_x, x0[ix], xf[ix]});
    hi_x = std::max({hi_x, x0[ix], xf[ix]});
    lo_y = std::min({lo_y, x0[iy], xf[iy]});
    hi_y = std::max({hi_y, x0[iy], xf[iy]});
  }
  for (const CircularObstacle& o : g.obstacles()) {
    lo_x = std::min(lo_x, o.x - o.radius);
    hi_x = std::max(hi_x, o.x + o.radius);
    lo_y = std::min(lo_y, o.y - o.radius);
    hi_y = std::max(hi_y, o.y + o.radius);
  }
  const double size = std::max({hi_x - lo_x, hi_y - lo_y, g.min_distance()});
  for (int i = 0; i < n; ++i) scale[i] = std::max(1.0, std::abs(xf[i] - x0[i]));
  for (int j = 0; j < g.robot_count(); ++j) {
    const RobotModel& model = *g.robot(j).model;
    for (const int c : {model.position_x_index(), model.position_y_index()})
      if (size > 0.0 && std::isfinite(size)) scale[g.state_offset(j) + c] = size;
  }
  const Eigen::VectorXd half = 0.5 * (g.control_upper() - g.control_lower());
  for (int c = 0; c < m; ++c) scale[n + c] = half[c] > 0.0 ? half[c] : 1.0;
  scale[n + m] = 0.0;  // t_f: relative to itself (t_f > 0 by its bounds)
  return scale;
}

// Robots in groups of which no two share a partner (greedy, in robot order): their Hessian
// columns come from one pair of sweeps (TapeUse). partners[j] holds j itself.
void group_robots(const std::vector<std::vector<int>>& partners, std::vector<std::vector<int>>& groups,
                  std::vector<int>& mark) {
  const int R = static_cast<int>(partners.size());
  groups.clear();
  mark.assign(static_cast<std::size_t>(R) * R, 0);  // mark[g·R + l]: robot l is a partner of group g's
  for (int j = 0; j < R; ++j) {
    std::size_t g = 0;
    for (; g < groups.size(); ++g) {
      bool clash = false;
      for (const int l : partners[j]) clash = clash || mark[g * R + l];
      if (!clash) break;
    }
    if (g == groups.size()) groups.emplace_back();
    groups[g].push_back(j);
    for (const int l : partners[j]) mark[g * R + l] = 1;
  }
}

}  // namespace

// One thread's buffers for the Hessian's interval blocks.
struct HessianWork {
  AdjointBuffers b;
  Eigen::VectorXd zp, gp, gm;  // the stepped point and the gradients at its ±steps
  std::vector<double> t_plus;  // each moved robot's t_f share at the +step
  std::vector<double> step;    // the interval's difference step of each local variable
  std::vector<std::vector<int>> partners, groups;
  std::vector<int> mark, together;
  std::vector<char> moved;
  HessianWork(const Eigen::VectorXd& z, int n, int m, int substeps, int robots)
      : b(n, m, substeps, robots), zp(z), partners(robots), moved(robots, 0) {}
};

// A local variable's difference step: 1e-6 of its scale or of its distance from its start (its
// box's centre for a control, 0 for t_f), whichever is larger (difference_scales).
struct DifferenceSteps {
  Eigen::VectorXd scale;
  std::vector<double> from;
};

int ShootingTranscription::robot_local(int j, int s) const {
  const RobotModel& model = *problem_.group.robot(j).model;
  if (s < model.state_size()) return problem_.group.state_offset(j) + s;
  if (s < model.state_size() + model.control_size()) return n_ + problem_.group.control_offset(j) + s - model.state_size();
  return -1;
}

void ShootingTranscription::hessian_block(const Eigen::VectorXd& z, int k, double sigma, const double* lambda,
                                          const DifferenceSteps& steps, HessianWork& w, Eigen::MatrixXd& H,
                                          const StopRequest* stop) const {
  const int P = local_size();
  H.setZero();
  if (stop && *stop && (*stop)()) return;
  local_lagrangian_gradient(z, k, sigma, lambda, w.b, w.gp, {TapeUse::kRecord});
  if (settings_.mode == ConstraintMode::kSoft) active_robots(w.b, w.partners);
  else hard_partners(k, lambda, w.partners);
  w.step.resize(P);
  for (int c = 0; c < P; ++c) w.step[c] = difference_step(z, k, c, steps);
  // t_f's column: every robot moves.
  const int i = local_to_global(k, P - 1);
  const double h = w.step[P - 1];
  w.zp[i] = z[i] + h;
  local_lagrangian_gradient(w.zp, k, sigma, lambda, w.b, w.gp, {TapeUse::kAll});
  w.zp[i] = z[i] - h;
  local_lagrangian_gradient(w.zp, k, sigma, lambda, w.b, w.gm, {TapeUse::kAll});
  w.zp[i] = z[i];
  H.col(P - 1) = (w.gp - w.gm) / (2.0 * h);
  group_robots(w.partners, w.groups, w.mark);
  for (const std::vector<int>& group : w.groups) {
    if (stop && *stop && (*stop)()) return;
    group_columns(z, k, sigma, lambda, group, w, H);
  }
}

double ShootingTranscription::difference_step(const Eigen::VectorXd& z, int k, int c, const DifferenceSteps& steps) const {
  return 1e-6 * std::max(steps.scale[c], std::abs(z[local_to_global(k, c)] - steps.from[c]));
}

void ShootingTranscription::group_columns(const Eigen::VectorXd& z, int k, double sigma, const double* lambda,
                                          const std::vector<int>& group, HessianWork& w, Eigen::MatrixXd& H) const {
  const Group& g = problem_.group;
  const int P = local_size();
  w.together.clear();
  int slots = 0;
  for (const int j : group) {
    w.moved[j] = 1;
    w.together.insert(w.together.end(), w.partners[j].begin(), w.partners[j].end());
    slots = std::max(slots, g.robot(j).model->state_size() + g.robot(j).model->control_size());
  }
  std::sort(w.together.begin(), w.together.end());
  const TapeUse use{TapeUse::kReplay, &w.moved, &group, &w.partners, &w.together};
  for (int s = 0; s < slots; ++s) {
    for (const int sign : {1, -1}) {
      for (const int j : group)
        if (const int c = robot_local(j, s); c >= 0)
          w.zp[local_to_global(k, c)] = z[local_to_global(k, c)] + sign * w.step[c];
      local_lagrangian_gradient(w.zp, k, sigma, lambda, w.b, sign > 0 ? w.gp : w.gm, use);
      if (sign > 0) w.t_plus = w.b.t_robot;
    }
    for (const int j : group) {
      const int c = robot_local(j, s);
      if (c < 0) continue;
      w.zp[local_to_global(k, c)] = z[local_to_global(k, c)];
      const double h2 = 2.0 * w.step[c];
      // Robot j's column: the rows of its partners (the others' are zero) and t_f's, its own share.
      for (const int l : w.partners[j]) {
        const RobotModel& model = *g.robot(l).model;
        for (int s2 = 0; s2 < model.state_size() + model.control_size(); ++s2) {
          const int r = robot_local(l, s2);
          H(r, c) = (w.gp[r] - w.gm[r]) / h2;
        }
      }
      H(P - 1, c) = (w.t_plus[j] - w.b.t_robot[j]) / h2;
    }
  }
  for (const int j : group) w.moved[j] = 0;
}

void ShootingTranscription::hessian(const Eigen::VectorXd& z, double sigma, const double* lambda,
                                    std::vector<double>& values, const StopRequest* stop) const {
  const int P = local_size();
  std::vector<Eigen::MatrixXd> blocks(N_, Eigen::MatrixXd(P, P));
  const Group& g = problem_.group;
  std::vector<HessianWork> work(workers(), HessianWork(z, n_, m_, settings_.substeps, g.robot_count()));
  DifferenceSteps steps{difference_scales(g, n_, m_), std::vector<double>(P, 0.0)};
  const Eigen::VectorXd x0 = g.initial_state();
  const Eigen::VectorXd centre = 0.5 * (g.control_upper() + g.control_lower());
  for (int i = 0; i < n_; ++i) steps.from[i] = x0[i];
  for (int c = 0; c < m_; ++c) steps.from[n_ + c] = centre[c];
  for_each_interval([&](int k, int worker) { hessian_block(z, k, sigma, lambda, steps, work[worker], blocks[k], stop); });
  // Summed in interval order on this thread: the t_f entries are shared by every interval.
  values.assign(hessian_structure_.size(), 0.0);
  for (int k = 0; k < N_; ++k) {
    const Eigen::MatrixXd& H = blocks[k];
    std::size_t at = 0;
    for (int a = 0; a < P; ++a)
      for (int b = 0; b <= a; ++b, ++at)
        if (const int slot = hessian_slots_[k][at]; slot >= 0) values[slot] += 0.5 * (H(a, b) + H(b, a));
  }
}

}  // namespace ocp_group
