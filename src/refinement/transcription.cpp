#include "ocp_group/refinement/transcription.hpp"

#include "transcription_buffers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ocp_group {

bool TranscriptionSettings::IsValid(std::string* why) const {
  std::ostringstream err;
  if (intervals < 2 || intervals > 5000) err << "intervals must be in [2, 5000], got " << intervals << "; ";
  if (substeps < 2 || substeps > 64 || substeps % 2 != 0)
    err << "substeps must be even and in [2, 64], got " << substeps << "; ";
  if (!(margin >= 0.0 && std::isfinite(margin))) err << "margin must be finite and >= 0, got " << margin << "; ";
  if (!(t_f_lower > 0.0 && t_f_lower < t_f_upper && std::isfinite(t_f_upper)))
    err << "final-time bounds must satisfy 0 < lower < upper < inf, got [" << t_f_lower << ", " << t_f_upper << "]; ";
  for (std::size_t i = 0; i < check_points.size(); ++i) {
    const CheckPoint& c = check_points[i];
    if (c.interval < 0 || c.interval >= intervals || !(c.fraction > 0.0 && c.fraction < 1.0) || c.constraint < 0) {
      err << "check point " << i << " must have an interval in [0, " << intervals << "), a fraction in (0, 1) and a "
          << "constraint >= 0; ";
      break;
    }
    if (i > 0 && c < check_points[i - 1]) {
      err << "check points must be sorted; ";
      break;
    }
  }
  if (!point_constraints.empty()) {
    if (static_cast<int>(point_constraints.size()) != 2 * intervals - 1)
      err << "point constraints must be one list per node and midpoint (" << 2 * intervals - 1 << "), got "
          << point_constraints.size() << "; ";
    for (const std::vector<int>& list : point_constraints)
      if (!std::is_sorted(list.begin(), list.end()) || std::adjacent_find(list.begin(), list.end()) != list.end() ||
          (!list.empty() && list.front() < 0)) {
        err << "each point's constraints must be increasing and >= 0; ";
        break;
      }
  }
  if (!interval_fractions.empty()) {
    double sum = 0.0;
    bool positive = true;
    for (double w : interval_fractions) {
      positive = positive && w > 0.0 && std::isfinite(w);
      sum += w;
    }
    if (static_cast<int>(interval_fractions.size()) != intervals)
      err << "interval fractions must be one per interval (" << intervals << "), got " << interval_fractions.size() << "; ";
    else if (!positive)
      err << "interval fractions must be finite and > 0; ";
    else if (!(std::abs(sum - 1.0) <= 1e-9))
      err << "interval fractions must sum to 1, got " << sum << "; ";
  }
  const std::string s = err.str();
  if (why) *why = s.empty() ? "" : s.substr(0, s.size() - 2);
  return s.empty();
}

struct ShootingTranscription::Work {
  // Per interval k: the end state, the midpoint state (hard mode) and their sensitivities per robot;
  // the penalty integral over the interval and its gradient in the interval's local layout
  // [X_k (n), U_k (m), t_f]; whether its numbers stayed finite. Each interval's slots are written by
  // one thread only.
  std::vector<std::vector<RobotSensitivity>> end, mid;
  std::vector<std::vector<RobotSensitivity>> extra;  // per check point (hard mode)
  std::vector<double> obstacle_integral, collision_integral;
  std::vector<Eigen::VectorXd> penalty_gradient;
  std::vector<char> finite;
  std::vector<StageBuffers> buffers;  // one per worker

  Work(int intervals, int robots, int n, int workers)
      : end(intervals), mid(intervals), obstacle_integral(intervals, 0.0), collision_integral(intervals, 0.0),
        penalty_gradient(intervals), finite(intervals, 1), buffers(workers, StageBuffers(robots, n)) {}
  bool all_finite() const { return std::all_of(finite.begin(), finite.end(), [](char f) { return f != 0; }); }
};

ShootingTranscription::ShootingTranscription(const Problem& problem, const TranscriptionSettings& settings)
    : problem_(problem), settings_(settings) {
  std::string why;
  if (!settings_.IsValid(&why)) throw std::invalid_argument("invalid transcription settings: " + why);
  N_ = settings_.intervals;
  // A grid given as N equal shares 1/N is the uniform one, computed as such (bit for bit).
  if (std::all_of(settings_.interval_fractions.begin(), settings_.interval_fractions.end(),
                  [&](double w) { return w == 1.0 / N_; }))
    settings_.interval_fractions.clear();
  if (!settings_.interval_fractions.empty()) {
    // Node times as shares of t_f: partial sums, scaled so that the last node is 1 exactly.
    node_share_.assign(N_ + 1, 0.0);
    for (int k = 0; k < N_; ++k) node_share_[k + 1] = node_share_[k] + settings_.interval_fractions[k];
    const double total = node_share_[N_];
    for (double& t : node_share_) t /= total;
    node_share_[N_] = 1.0;
  }
  n_ = problem_.group.state_size();
  m_ = problem_.group.control_size();
  const Group& g = problem_.group;
  rows_.defects = 0;
  rows_.terminal = N_ * n_;
  rows_.nodes = rows_.terminal + n_;
  rows_.intervals = N_;
  rows_.first.assign(2 * N_, rows_.nodes);
  if (settings_.mode == ConstraintMode::kHard) {
    rows_.per_point = g.constraint_count();
    const std::vector<std::vector<int>>& kept = settings_.point_constraints;
    for (int p = 0; p < 2 * N_ - 1; ++p) {
      if (kept.empty()) {
        for (int c = 0; c < rows_.per_point; ++c) rows_.constraint.push_back(c);
      } else {
        if (!kept[p].empty() && kept[p].back() >= rows_.per_point)
          throw std::invalid_argument("invalid transcription settings: point constraint out of range");
        rows_.constraint.insert(rows_.constraint.end(), kept[p].begin(), kept[p].end());
      }
      rows_.first[p + 1] = rows_.nodes + static_cast<int>(rows_.constraint.size());
    }
    rows_.midpoints = rows_.first[N_ - 1];
    rows_.extras = rows_.first[2 * N_ - 1];
    rows_.count = rows_.extras + static_cast<int>(settings_.check_points.size());
  } else {
    rows_.midpoints = rows_.extras = rows_.count = rows_.nodes;
  }
  checks_of_.assign(N_, {});
  if (settings_.mode == ConstraintMode::kHard)
    for (std::size_t i = 0; i < settings_.check_points.size(); ++i) {
      const CheckPoint& c = settings_.check_points[i];
      if (c.constraint >= rows_.per_point)
        throw std::invalid_argument("invalid transcription settings: check point constraint out of range");
      checks_of_[c.interval].push_back(static_cast<int>(i));
    }
  evaluate(Eigen::VectorXd::Zero(variable_count()), nullptr, nullptr, nullptr, nullptr);  // builds structure_
  build_hessian_structure();
}

void ShootingTranscription::bounds(Eigen::VectorXd& zl, Eigen::VectorXd& zu, Eigen::VectorXd& gl,
                                   Eigen::VectorXd& gu) const {
  const double inf = 1e20;  // IPOPT's default "no bound" threshold is 1e19
  const Group& g = problem_.group;
  zl.setConstant(variable_count(), -inf);
  zu.setConstant(variable_count(), inf);
  const Eigen::VectorXd x0 = g.initial_state();
  zl.segment(state_index(0), n_) = x0;
  zu.segment(state_index(0), n_) = x0;
  const Eigen::VectorXd ul = g.control_lower(), uu = g.control_upper();
  for (int k = 0; k < N_; ++k) {
    zl.segment(control_index(k), m_) = ul;
    zu.segment(control_index(k), m_) = uu;
  }
  zl[time_index()] = settings_.t_f_lower;
  zu[time_index()] = settings_.t_f_upper;
  gl.setZero(constraint_count());
  gu.setZero(constraint_count());
  gl.segment(N_ * n_, n_) = g.target_state();
  gu.segment(N_ * n_, n_) = g.target_state();
  gu.tail(inequality_count()).setConstant(inf);
}

namespace {

// RK4's stage offsets c_s and weights w_s (the step is x + h/6·Σ w_s k_s).
constexpr double kStageC[4] = {0.0, 0.5, 0.5, 1.0};
constexpr double kStageW[4] = {1.0, 2.0, 2.0, 1.0};

// The variational RK4 substep of one robot, in three parts that propagate() interleaves with the
// group's penalties at each stage (they couple the robots) and probe() runs robot by robot: the
// state x and its sensitivity D = ∂x/∂(x_k, u_k, t_f) are carried together, h = t_f·dh.

// Stage s's state ξ_s = x + c_s·h·k_{s−1} of robot j (and its sensitivity), from the substep's start.
void robot_stage_state(const RobotSensitivity& from, StageBuffers& buf, int j, int s, double h, double dh, bool sens) {
  RobotSensitivity& st = buf.stage[j];
  st.x = from.x;
  if (sens) st.D = from.D;
  if (s > 0) {
    const double c = kStageC[s];
    st.x += c * h * buf.k_prev[j];
    if (sens) {
      st.D += c * h * buf.dk_prev[j];
      st.D.col(st.D.cols() - 1) += c * dh * buf.k_prev[j];
    }
  }
}

// Stage s's derivative k_s = f(ξ_s, u) of robot j and its sensitivity A dξ + B du, added to the
// substep's sums with RK4's weight w_s; u: the robot's controls.
void robot_stage_derivative(const RobotModel& model, const double* u, StageBuffers& buf, int j, int s, bool sens) {
  const int nj = model.state_size(), mj = model.control_size();
  buf.k_prev[j].resize(nj);
  model.dynamics(buf.stage[j].x.data(), u, buf.k_prev[j].data());
  if (sens) {
    model.jacobians(buf.stage[j].x.data(), u, buf.A, buf.B);
    buf.dk_prev[j].noalias() = buf.A * buf.stage[j].D;
    buf.dk_prev[j].middleCols(nj, mj) += buf.B;
  }
  buf.k_sum[j] += kStageW[s] * buf.k_prev[j];
  if (sens) buf.dk_sum[j] += kStageW[s] * buf.dk_prev[j];
}

// The substep's end: x += h/6·Σ w_s k_s, and D with it (h's own share, dh/6·Σ, in t_f's column).
void robot_substep_end(RobotSensitivity& x, const StageBuffers& buf, int j, double h, double dh, bool sens) {
  x.x += (h / 6.0) * buf.k_sum[j];
  if (sens) {
    x.D += (h / 6.0) * buf.dk_sum[j];
    x.D.col(x.D.cols() - 1) += (dh / 6.0) * buf.k_sum[j];
  }
}

}  // namespace

void ShootingTranscription::propagate(const Eigen::VectorXd& z, int k, Work& w, StageBuffers& buf, bool sens) const {
  const Group& g = problem_.group;
  const int R = g.robot_count(), S = settings_.substeps;
  const double t_f = z[time_index()];
  const double dh = step_share(k);  // ∂h/∂t_f
  const double h = t_f * dh;
  const double a = problem_.cost.a, b = problem_.cost.b;
  double obstacle_sum = 0.0, collision_sum = 0.0;
  Eigen::VectorXd& dL = w.penalty_gradient[k];
  dL.setZero(n_ + m_ + 1);
  for (int j = 0; j < R; ++j) {
    const int nj = g.robot(j).model->state_size(), mj = g.robot(j).model->control_size();
    buf.cur[j].x = z.segment(state_index(k) + g.state_offset(j), nj);
    buf.cur[j].D.setZero(nj, nj + mj + 1);
    buf.cur[j].D.leftCols(nj).setIdentity();
  }
  for (int sub = 0; sub < S; ++sub) {
    for (int j = 0; j < R; ++j) {
      buf.k_sum[j].setZero(buf.cur[j].x.size());
      buf.dk_sum[j].setZero(buf.cur[j].D.rows(), buf.cur[j].D.cols());
    }
    for (int s = 0; s < 4; ++s) {
      // Stage states of every robot, then the penalty at the stage (it couples the robots).
      for (int j = 0; j < R; ++j) {
        robot_stage_state(buf.cur[j], buf, j, s, h, dh, sens);
        buf.group_state.segment(g.state_offset(j), buf.stage[j].x.size()) = buf.stage[j].x;
      }
      double obs = 0.0, col = 0.0;
      buf.penalty_grad.setZero(n_);
      g.penalties(buf.group_state.data(), a, b, sens ? buf.penalty_grad.data() : nullptr, &obs, &col);
      const double weight = kStageW[s] / 6.0;
      obstacle_sum += weight * h * obs;
      collision_sum += weight * h * col;
      if (sens) {
        const double P = a * obs + b * col;
        dL[n_ + m_] += weight * dh * P;
        for (int j = 0; j < R; ++j) {
          const int nj = g.robot(j).model->state_size(), mj = g.robot(j).model->control_size();
          const Eigen::RowVectorXd gj =
              weight * h * buf.penalty_grad.segment(g.state_offset(j), nj).transpose() * buf.stage[j].D;
          dL.segment(g.state_offset(j), nj) += gj.head(nj).transpose();
          dL.segment(n_ + g.control_offset(j), mj) += gj.segment(nj, mj).transpose();
          dL[n_ + m_] += gj[nj + mj];
        }
      }
      for (int j = 0; j < R; ++j)
        robot_stage_derivative(*g.robot(j).model, z.data() + control_index(k) + g.control_offset(j), buf, j, s, sens);
    }
    for (int j = 0; j < R; ++j) {
      robot_substep_end(buf.cur[j], buf, j, h, dh, sens);
      if (!buf.cur[j].x.allFinite()) w.finite[k] = 0;
    }
    if (sub == S / 2 - 1) w.mid[k] = buf.cur;
  }
  w.end[k] = buf.cur;
  w.obstacle_integral[k] = obstacle_sum;
  w.collision_integral[k] = collision_sum;
}

void ShootingTranscription::probe(const Eigen::VectorXd& z, int k, double theta, StageBuffers& buf, bool sens,
                                  std::vector<RobotSensitivity>& out, int ja, int jb) const {
  const Group& g = problem_.group;
  const int R = g.robot_count(), S = settings_.substeps;
  const double dh = uniform() ? theta / (N_ * S) : theta * settings_.interval_fractions[k] / S;  // ∂h/∂t_f
  const double h = z[time_index()] * dh;
  if (static_cast<int>(out.size()) != R) out.resize(R);
  const auto wanted = [&](int j) { return (ja < 0 && jb < 0) || j == ja || j == jb; };
  for (int j = 0; j < R; ++j) {
    if (!wanted(j)) continue;
    const int nj = g.robot(j).model->state_size(), mj = g.robot(j).model->control_size();
    out[j].x = z.segment(state_index(k) + g.state_offset(j), nj);
    out[j].D.setZero(nj, nj + mj + 1);
    out[j].D.leftCols(nj).setIdentity();
  }
  for (int sub = 0; sub < S; ++sub)
    for (int j = 0; j < R; ++j) {
      // The robots do not couple without penalties: each robot's RK4 step alone.
      if (!wanted(j)) continue;
      const RobotModel& model = *g.robot(j).model;
      const int nj = model.state_size(), mj = model.control_size();
      const double* u = z.data() + control_index(k) + g.control_offset(j);
      buf.k_sum[j].setZero(nj);
      if (sens) buf.dk_sum[j].setZero(nj, nj + mj + 1);
      for (int s = 0; s < 4; ++s) {
        robot_stage_state(out[j], buf, j, s, h, dh, sens);
        robot_stage_derivative(model, u, buf, j, s, sens);
      }
      robot_substep_end(out[j], buf, j, h, dh, sens);
    }
}

void ShootingTranscription::state_at(const Eigen::VectorXd& z, int k, double theta, Eigen::VectorXd& x) const {
  const Group& g = problem_.group;
  StageBuffers buf(g.robot_count(), n_);
  std::vector<RobotSensitivity> states;
  probe(z, k, theta, buf, false, states);
  x.resize(n_);
  for (int j = 0; j < g.robot_count(); ++j) x.segment(g.state_offset(j), states[j].x.size()) = states[j].x;
}

namespace {

// The constraint rows g and their Jacobian entries as evaluate() writes them, row by row, in one
// fixed order for structure and values; any output may be null.
struct RowWriter {
  const ShootingTranscription& tr;
  const Eigen::VectorXd& z;
  Eigen::VectorXd* gvec;
  std::vector<double>* jac;
  std::vector<JacobianEntry>* structure;  // non-null: the structure is being built
  std::size_t at = 0;                     // the next Jacobian entry
  int row = 0;                            // the next row

  void entry(int r, int col, double value) {
    if (structure) structure->push_back({r, col});
    if (jac) (*jac)[at] = value;
    ++at;
  }
  // Robot j's interval parameters [X_k^j, U_k^j, t_f] with sensitivity row `row_values` (scaled by s).
  void robot_params(int r, int k, int j, const Eigen::RowVectorXd& d) {
    const Group& g = tr.problem().group;
    const int nj = g.robot(j).model->state_size(), mj = g.robot(j).model->control_size();
    for (int c = 0; c < nj; ++c) entry(r, tr.state_index(k) + g.state_offset(j) + c, d[c]);
    for (int c = 0; c < mj; ++c) entry(r, tr.control_index(k) + g.control_offset(j) + c, d[nj + c]);
  }
};

// The defect rows X_{k+1} − x_k(end) of every interval, then the terminal rows X_N.
void defect_rows(RowWriter& out, const std::vector<std::vector<RobotSensitivity>>& end) {
  const ShootingTranscription& tr = out.tr;
  const Group& g = tr.problem().group;
  const int N = tr.intervals(), R = g.robot_count(), n = g.state_size();
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < R; ++j) {
      const int nj = g.robot(j).model->state_size();
      const RobotSensitivity& e = end[k][j];
      for (int r = 0; r < nj; ++r, ++out.row) {
        const int next = tr.state_index(k + 1) + g.state_offset(j) + r;
        if (out.gvec) (*out.gvec)[out.row] = out.z[next] - e.x[r];
        out.robot_params(out.row, k, j, -e.D.row(r));
        out.entry(out.row, tr.time_index(), -e.D(r, e.D.cols() - 1));
        out.entry(out.row, next, 1.0);
      }
    }
  for (int i = 0; i < n; ++i, ++out.row) {
    if (out.gvec) (*out.gvec)[out.row] = out.z[tr.state_index(N) + i];
    out.entry(out.row, tr.state_index(N) + i, 1.0);
  }
}

// Robot j's position in `s`, and (if asked) its rows of sensitivities.
Eigen::Vector2d robot_position(const Group& g, const RobotSensitivity& s, int j, Eigen::RowVectorXd* dx, Eigen::RowVectorXd* dy) {
  const RobotModel& model = *g.robot(j).model;
  if (dx) *dx = s.D.row(model.position_x_index());
  if (dy) *dy = s.D.row(model.position_y_index());
  return Eigen::Vector2d(s.x[model.position_x_index()], s.x[model.position_y_index()]);
}

// Node k's states (no sensitivities but the identity).
std::vector<RobotSensitivity> node_states(const ShootingTranscription& tr, const Eigen::VectorXd& z, int k) {
  const Group& g = tr.problem().group;
  const int R = g.robot_count();
  std::vector<RobotSensitivity> node(R);
  for (int j = 0; j < R; ++j) {
    const RobotModel& model = *g.robot(j).model;
    const int nj = model.state_size(), mj = model.control_size();
    node[j].x = z.segment(tr.state_index(k) + g.state_offset(j), nj);
    node[j].D.setZero(nj, nj + mj + 1);
    node[j].D.leftCols(nj).setIdentity();
  }
  return node;
}

// Constraint c (robot j's obstacle o at j·O + o, then the pairs) of interval k's parameters at
// `states`; `inside`: a point inside the interval (it depends on t_f too).
void constraint_row(RowWriter& out, int k, const std::vector<RobotSensitivity>& states, int c, bool inside) {
  const ShootingTranscription& tr = out.tr;
  const Group& g = tr.problem().group;
  const double margin = tr.settings().margin;
  const int row = out.row;
  const Group::PhaseConstraint pc = g.phase_constraint(c);
  const double r = g.required_distance(c) + margin;
  if (!pc.is_pair()) {
    const int j = pc.robot;
    const CircularObstacle& o = g.obstacles()[pc.obstacle];
    Eigen::RowVectorXd dx, dy;
    const Eigen::Vector2d p = robot_position(g, states[j], j, &dx, &dy);
    const double ex = p.x() - o.x, ey = p.y() - o.y;
    if (out.gvec) (*out.gvec)[row] = ex * ex + ey * ey - r * r;
    const Eigen::RowVectorXd d = 2.0 * ex * dx + 2.0 * ey * dy;
    out.robot_params(row, k, j, d);
    if (inside) out.entry(row, tr.time_index(), d[d.size() - 1]);
  } else {
    const int j = pc.robot, l = pc.other;
    Eigen::RowVectorXd djx, djy, dlx, dly;
    const Eigen::Vector2d pj = robot_position(g, states[j], j, &djx, &djy), pl = robot_position(g, states[l], l, &dlx, &dly);
    const double ex = pj.x() - pl.x(), ey = pj.y() - pl.y();
    if (out.gvec) (*out.gvec)[row] = ex * ex + ey * ey - r * r;
    const Eigen::RowVectorXd dj = 2.0 * ex * djx + 2.0 * ey * djy;
    const Eigen::RowVectorXd dl = -2.0 * ex * dlx - 2.0 * ey * dly;
    out.robot_params(row, k, j, dj);
    out.robot_params(row, k, l, dl);
    if (inside) out.entry(row, tr.time_index(), dj[dj.size() - 1] + dl[dl.size() - 1]);
  }
  ++out.row;
}

// The hard rows: every constraint at the interior nodes, at the midpoints, then at the extra check
// points.
void hard_rows(RowWriter& out, const std::vector<std::vector<RobotSensitivity>>& mid,
               const std::vector<std::vector<RobotSensitivity>>& extra) {
  const ShootingTranscription& tr = out.tr;
  const int N = tr.intervals();
  const ConstraintRows& rows = tr.rows();
  for (int k = 1; k < N; ++k) {
    const std::vector<RobotSensitivity> node = node_states(tr, out.z, k);
    for (int c : rows.constraints_at(rows.node_point(k))) constraint_row(out, k, node, c, false);
  }
  for (int k = 0; k < N; ++k)
    for (int c : rows.constraints_at(rows.midpoint_point(k))) constraint_row(out, k, mid[k], c, true);
  for (std::size_t i = 0; i < tr.settings().check_points.size(); ++i) {
    const CheckPoint& cp = tr.settings().check_points[i];
    constraint_row(out, cp.interval, extra[i], cp.constraint, true);
  }
}

}  // namespace

bool ShootingTranscription::evaluate(const Eigen::VectorXd& z, double* objective, Eigen::VectorXd* gradient,
                                     Eigen::VectorXd* gvec, std::vector<double>* jac) const {
  const Group& g = problem_.group;
  const int R = g.robot_count();
  const bool build_structure = structure_.empty();
  const bool sens = gradient || jac || build_structure;
  Work w(N_, R, n_, workers());
  const bool soft = settings_.mode == ConstraintMode::kSoft;
  if (!soft) w.extra.resize(settings_.check_points.size());
  for_each_interval([&](int k, int worker) {
    propagate(z, k, w, w.buffers[worker], sens);
    if (!soft)
      for (int i : checks_of_[k]) {
        // Only the robots of the point's constraint.
        const Group::PhaseConstraint pc = problem_.group.phase_constraint(settings_.check_points[i].constraint);
        probe(z, k, settings_.check_points[i].fraction, w.buffers[worker], sens, w.extra[i], pc.robot, pc.other);
      }
  });
  bool finite = w.all_finite();

  const double a = problem_.cost.a, b = problem_.cost.b;
  if (objective) {
    double J = z[time_index()];
    if (soft)
      for (int k = 0; k < N_; ++k) J += a * w.obstacle_integral[k] + b * w.collision_integral[k];
    *objective = J;
    if (!std::isfinite(J)) finite = false;
  }
  if (gradient) {
    gradient->setZero(variable_count());
    (*gradient)[time_index()] = 1.0;
    if (soft)
      for (int k = 0; k < N_; ++k) {
        const Eigen::VectorXd& dL = w.penalty_gradient[k];
        gradient->segment(state_index(k), n_) += dL.head(n_);
        gradient->segment(control_index(k), m_) += dL.segment(n_, m_);
        (*gradient)[time_index()] += dL[n_ + m_];
      }
  }

  // Constraint rows and Jacobian entries, in one fixed order for structure and values.
  std::vector<JacobianEntry>* structure = build_structure ? const_cast<std::vector<JacobianEntry>*>(&structure_) : nullptr;
  if (jac) jac->assign(structure_.empty() ? 0 : structure_.size(), 0.0);
  if (gvec) gvec->setZero(constraint_count());
  RowWriter out{*this, z, gvec, jac, structure};
  defect_rows(out, w.end);
  if (!soft) hard_rows(out, w.mid, w.extra);
  if (gvec && !gvec->allFinite()) finite = false;
  return finite;
}

void ShootingTranscription::penalty_integrals(const Eigen::VectorXd& z, double* p_phi, double* p_chi) const {
  Work w(N_, problem_.group.robot_count(), n_, workers());
  for_each_interval([&](int k, int worker) { propagate(z, k, w, w.buffers[worker], false); });
  double phi = 0.0, chi = 0.0;
  for (int k = 0; k < N_; ++k) {
    phi += w.obstacle_integral[k];
    chi += w.collision_integral[k];
  }
  if (p_phi) *p_phi = problem_.cost.a * phi;
  if (p_chi) *p_chi = problem_.cost.b * chi;
}

double ShootingTranscription::step_share(int k) const {
  const int S = settings_.substeps;
  return uniform() ? 1.0 / (N_ * S) : settings_.interval_fractions[k] / S;
}

double ShootingTranscription::node_time(double t_f, int k) const {
  return uniform() ? t_f * k / N_ : t_f * node_share_[k];
}

void ShootingTranscription::for_each_interval(const std::function<void(int, int)>& task) const {
  if (pool_) {
    pool_->run(N_, task);
  } else {
    for (int k = 0; k < N_; ++k) task(k, 0);
  }
}

}  // namespace ocp_group
