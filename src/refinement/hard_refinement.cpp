#include "ocp_group/refinement/hard_refinement.hpp"

#include "ocp_group/refinement/dual_start.hpp"
#include "ocp_group/refinement/weighted_fallback.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <string>

namespace ocp_group {

namespace {

// The mesh refinement stops when a round moves t_f by less than this (relative), and never grows
// the grid beyond kMeshGrowth times the full grid's intervals.
constexpr double kMeshTolerance = 1e-4;
constexpr int kMeshGrowth = 4;
constexpr int kMeshParts = 4;  // a marked interval becomes this many
int limits_of_mesh(int intervals) { return kMeshGrowth * intervals; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string number_text(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

// One solve of the hard stages, as a progress line: what it was, then its outcome.
void say_solve(const Problem& p, const RefineProgress& progress, const std::string& what, const StartResult& r) {
  if (!progress) return;
  std::ostringstream o;
  o.precision(6);
  o << what << ": t_f = " << r.nlp.t_f << " (" << to_string(r.nlp.status) << ", " << r.nlp.iterations << " iterations, "
    << seconds_text(r.nlp.seconds) << "), clearance ";
  o.precision(3);
  o << r.verification.min_obstacle_clearance << ", robot distance " << r.verification.min_robot_distance;
  if (const auto& set = r.transcription.point_constraints; !set.empty()) {
    std::size_t kept = 0;
    for (const std::vector<int>& list : set) kept += list.size();
    o << ", working set " << kept << " of " << set.size() * static_cast<std::size_t>(p.group.constraint_count())
      << " point rows";
  }
  if (!r.reached) o << ", targets missed";
  progress(o.str());
}

// The verified full-grid solve of `ts` from z0 (hot unless `kind` says), on a working set of the
// hard rows for a big group (solve_on_working_set), as the refinement stage's own. `from` (may be
// null): the solve z0 comes from, whose multipliers are carried to ts's grid (dual_start.hpp);
// `from_grid` (may be null): its transcription, when the caller holds one.
StartResult solve_hard(const Problem& p, const StartGuess& candidate, const TranscriptionSettings& ts,
                       const Eigen::VectorXd& z0, const HardOptions& options, WorkerPool* pool,
                       const StopRequest& stop, StartKind kind = StartKind::kHot, const StartResult* from = nullptr,
                       const ShootingTranscription* from_grid = nullptr) {
  StartResult out;
  out.transcription = ts;
  if (from) {
    std::optional<ShootingTranscription> built;
    if (!from_grid) from_grid = &built.emplace(p, from->transcription);
    out.nlp = solve_on_working_set(p, out.transcription, z0, options.nlp, pool, stop, kind, from_grid,
                                   &from->nlp.duals);
  } else {
    out.nlp = solve_on_working_set(p, out.transcription, z0, options.nlp, pool, stop, kind);
  }
  out.nlp.route = candidate.route;
  out.nlp.search_value = candidate.search_value;
  const ShootingTranscription tr(p, out.transcription);
  if (out.nlp.z.size() != tr.variable_count()) out.nlp.z = z0;
  out.trajectory = trajectory_of(tr, out.nlp.z);
  const Evaluation nlp_value = reached_evaluation(p, out.nlp.t_f, out.nlp.p_phi, out.nlp.p_chi);
  out.verification = verify_controls(p, *recorded_controls(out.trajectory), nlp_value);
  const Verification& v = out.verification;
  out.reached = v.simulated && v.terminal_error < p.cost.epsilon && out.nlp.converged();
  out.feasible = out.reached && hard_violation(p, v) <= kHardClearanceTolerance;
  return out;
}

// Mesh refinement: which intervals of a hard solution z to split. A constraint row (node,
// midpoint or check point) within kContact of its bound, relative to the required distance
// squared (g = ‖Δp‖² − r², so the distance is within ~kContact/2 of r), marks its interval (a node
// both intervals beside it): on a contact arc the piecewise-constant control traces chords whose
// checks push the path out by their sagitta, ∝ the interval's length². A control component that
// jumps by more than kSwitch of its range between two intervals marks both: the switch is held
// to a node of the grid.
constexpr double kContact = 1e-4;
constexpr double kSwitch = 0.1;

std::vector<char> intervals_to_split(const ShootingTranscription& tr, const Eigen::VectorXd& z) {
  const Group& g = tr.problem().group;
  const int N = tr.intervals(), m = g.control_size();
  std::vector<char> split(N, 0);
  Eigen::VectorXd gv;
  tr.evaluate(z, nullptr, nullptr, &gv, nullptr);
  const ConstraintRows& rows = tr.rows();
  const double margin = tr.settings().margin;
  const auto required = [&](int c) {
    const double r = g.required_distance(c) + margin;
    return r * r;
  };
  const auto near = [&](int row, int c) { return gv.size() > row && gv[row] <= kContact * required(c); };
  for (int k = 1; k < N; ++k) {
    const std::span<const int> at = rows.constraints_at(rows.node_point(k));
    for (std::size_t i = 0; i < at.size(); ++i)
      if (near(rows.node_row(k) + static_cast<int>(i), at[i])) split[k - 1] = split[k] = 1;
  }
  for (int k = 0; k < N; ++k) {
    const std::span<const int> at = rows.constraints_at(rows.midpoint_point(k));
    for (std::size_t i = 0; i < at.size(); ++i)
      if (near(rows.midpoint_row(k) + static_cast<int>(i), at[i])) split[k] = 1;
  }
  const std::vector<CheckPoint>& points = tr.settings().check_points;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (near(rows.extra_row(static_cast<int>(i)), points[i].constraint)) split[points[i].interval] = 1;
  const Eigen::VectorXd range = (g.control_upper() - g.control_lower()).cwiseMax(1e-12);
  for (int k = 0; k + 1 < N; ++k) {
    const Eigen::VectorXd jump = z.segment(tr.control_index(k + 1), m) - z.segment(tr.control_index(k), m);
    if ((jump.cwiseAbs().array() > kSwitch * range.array()).any()) split[k] = split[k + 1] = 1;
  }
  return split;
}

// `ts` with the intervals marked in `split` split into `parts` equal parts: their shares, and the
// check points moved to the part they lie in (one on a new node is dropped: a node checks every
// constraint).
TranscriptionSettings split_grid(const ShootingTranscription& tr, const std::vector<char>& split, int parts) {
  TranscriptionSettings ts = tr.settings();
  ts.point_constraints.clear();  // of the old grid: the next solve chooses its own
  const int N = tr.intervals();
  std::vector<int> first(N);  // the new index of each old interval's first part
  ts.interval_fractions.clear();
  for (int k = 0; k < N; ++k) {
    first[k] = static_cast<int>(ts.interval_fractions.size());
    const double w = tr.interval_share(k);
    const int q = split[k] ? parts : 1;
    for (int i = 0; i < q; ++i) ts.interval_fractions.push_back(w / q);
  }
  ts.intervals = static_cast<int>(ts.interval_fractions.size());
  std::vector<CheckPoint> moved;
  for (const CheckPoint& c : ts.check_points) {
    const int q = split[c.interval] ? parts : 1;
    const double at = c.fraction * q;
    const int part = std::min(q - 1, static_cast<int>(at));
    const double fraction = at - part;
    if (fraction > 1e-12 && fraction < 1.0 - 1e-12) moved.push_back({first[c.interval] + part, fraction, c.constraint});
  }
  std::sort(moved.begin(), moved.end());
  ts.check_points = std::move(moved);
  return ts;
}

}  // namespace

namespace {

// The working set's reach (solve_on_working_set): a point keeps the constraints whose distance is
// below (1 + kReach)·required; one left out that comes within (1 + kRecheck)·required at a
// solution joins. Measured against every row (reach 100) and reach 1 (docs/performance.md): reach 1
// left out constraints that a check-point round then crossed (t_f 3.0796 against 3.0443 on
// field_08_2, 310 iterations); reach 2 ended where every row did in as many or fewer iterations.
constexpr double kReach = 2.0;
constexpr double kRecheck = 1.0;
constexpr int kSetSolves = 3;     // solves of one working-set solve at most
constexpr double kLeastSetSeconds = 1.0;  // a growth solve needs this much of the budget left
constexpr int kWorkingSetRows = 10;

}  // namespace

bool uses_working_set(const Problem& p) { return p.group.constraint_count() >= kWorkingSetRows; }

namespace {

// Every point row's squared distance and required distance (a radius or d, plus the margin) at z,
// on ts's grid with every row: what the working set is chosen from, computed once per solution.
struct PointDistances {
  ConstraintRows rows;
  std::vector<double> distance2, required;  // at [row − rows.nodes]
};

PointDistances point_distances(const Problem& p, const TranscriptionSettings& ts, const Eigen::VectorXd& z) {
  const Group& g = p.group;
  TranscriptionSettings all = ts;
  all.mode = ConstraintMode::kHard;
  all.point_constraints.clear();
  all.check_points.clear();
  const ShootingTranscription tr(p, all);
  Eigen::VectorXd gv;
  tr.evaluate(z, nullptr, nullptr, &gv, nullptr);
  PointDistances out{tr.rows(), {}, {}};
  const ConstraintRows& rows = out.rows;
  for (int r = rows.nodes; r < rows.extras; ++r) {
    const int c = rows.constraint[r - rows.nodes];
    const double required = g.required_distance(c) + ts.margin;
    out.required.push_back(required);
    out.distance2.push_back(gv[r] + required * required);  // g = ‖Δ‖² − r²
  }
  return out;
}

// `kept` (empty, or one list per point) with every constraint closer than (1 + reach)·required.
std::vector<std::vector<int>> within_reach(const PointDistances& d, double reach, const std::vector<std::vector<int>>& kept) {
  const ConstraintRows& rows = d.rows;
  std::vector<std::vector<int>> out(2 * rows.intervals - 1);
  for (int q = 0; q < static_cast<int>(out.size()); ++q) {
    if (q < static_cast<int>(kept.size())) out[q] = kept[q];
    for (int r = rows.first[q]; r < rows.first[q + 1]; ++r) {
      const double limit = (1.0 + reach) * d.required[r - rows.nodes];
      if (!(d.distance2[r - rows.nodes] >= limit * limit)) out[q].push_back(rows.constraint[r - rows.nodes]);  // a non-finite value is kept
    }
    std::sort(out[q].begin(), out[q].end());
    out[q].erase(std::unique(out[q].begin(), out[q].end()), out[q].end());
  }
  return out;
}

}  // namespace

std::vector<std::vector<int>> hard_working_set(const Problem& p, const TranscriptionSettings& ts, const Eigen::VectorXd& z,
                                               double reach, const std::vector<std::vector<int>>& kept) {
  return within_reach(point_distances(p, ts, z), reach, kept);
}

NlpSolution solve_on_working_set(const Problem& p, TranscriptionSettings& ts, const Eigen::VectorXd& z0,
                                 const NlpOptions& options, WorkerPool* pool, const StopRequest& stop, StartKind kind,
                                 const ShootingTranscription* from, const NlpDuals* duals,
                                 const PrepareTranscription& prepare) {
  const bool working = ts.mode == ConstraintMode::kHard && uses_working_set(p);
  if (working && ts.point_constraints.empty()) ts.point_constraints = hard_working_set(p, ts, z0, kReach, {});
  NlpSolution out;
  int iterations = 0;
  double seconds = 0.0;
  TranscriptionSettings previous;  // the settings of the last solve, whose multipliers go on
  Eigen::VectorXd start = z0;
  for (int solve = 0;; ++solve) {
    ShootingTranscription tr(p, ts);
    tr.use_pool(pool);
    if (prepare) prepare(tr, start);
    NlpDuals carried;
    if (solve > 0) carried = prolong_duals(ShootingTranscription(p, previous), out.duals, tr);
    else if (from && duals) carried = prolong_duals(*from, *duals, tr);
    // The solves share one time limit: the working set is how one hard solve is done, not a
    // licence for three (field_32_1's fallback ran 3 × 60 s and ended at the limit still inside
    // an obstacle).
    NlpOptions budget = options;
    budget.max_seconds = options.max_seconds - seconds;
    out = solve_transcription(tr, start, budget, stop, solve == 0 ? kind : StartKind::kHot, &carried);
    iterations += out.iterations;
    seconds += out.seconds;
    // Only a converged solution says which left-out rows it comes near; one stopped at a limit
    // has spent the budget.
    if (!working || solve + 1 >= kSetSolves || (stop && stop()) || out.z.size() != tr.variable_count() ||
        !out.converged() || seconds >= options.max_seconds - kLeastSetSeconds)
      break;
    const PointDistances at = point_distances(p, ts, out.z);  // one evaluation for the check and the growth
    if (within_reach(at, kRecheck, ts.point_constraints) == ts.point_constraints) break;
    previous = ts;
    ts.point_constraints = within_reach(at, kReach, ts.point_constraints);
    start = out.z;
  }
  out.iterations = iterations;
  out.seconds = seconds;
  out.point_constraints = ts.point_constraints;
  return out;
}

StartResult refine_mesh(const Problem& p, const StartGuess& candidate, StartResult out, const HardOptions& options,
                        WorkerPool* pool, const StopRequest& stop, int* restoration_failures,
                        const RefineProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const int cap = std::min(limits_of_mesh(out.transcription.intervals), 5000);
  for (int round = 0; round < options.mesh_rounds && !(stop && stop()); ++round) {
    if (!(out.reached && out.nlp.converged())) break;
    const ShootingTranscription tr(p, out.transcription);
    const std::vector<char> split = intervals_to_split(tr, out.nlp.z);
    const int added = static_cast<int>(std::count(split.begin(), split.end(), 1)) * (kMeshParts - 1);
    if (added == 0 || tr.intervals() + added > cap) break;
    const TranscriptionSettings ts = split_grid(tr, split, kMeshParts);
    ShootingTranscription fine(p, ts);
    fine.use_pool(pool);
    const Eigen::VectorXd z0 = prolong_split(tr, out.nlp.z, fine);
    StartResult next = solve_hard(p, candidate, ts, z0, options, pool, stop, StartKind::kHot, &out, &tr);
    ++out.mesh_rounds;
    say_solve(p, progress, "mesh round " + std::to_string(round + 1) + " on " + std::to_string(ts.intervals) + " intervals", next);
    if (restoration_failures) *restoration_failures += next.nlp.status == NlpStatus::kRestorationFailure;
    if (!next.reached) break;  // keep the last grid that reached the targets
    const double change = std::abs(next.nlp.t_f - out.nlp.t_f) / std::max(out.nlp.t_f, 1e-12);
    next.mesh_rounds = out.mesh_rounds;
    out = std::move(next);
    if (change < kMeshTolerance) break;
  }
  out.mesh_seconds += seconds_since(t0);
  return out;
}

double hard_violation(const Problem& p, const Verification& v) {
  double worst = 0.0;
  if (std::isfinite(v.min_obstacle_clearance)) worst = std::max(worst, -v.min_obstacle_clearance);
  if (std::isfinite(v.min_robot_distance)) worst = std::max(worst, p.group.min_distance() - v.min_robot_distance);
  return worst;
}

namespace {

// Every constraint's violation (required distance − distance) at replay sample x, in the rows'
// constraint order (robot j's obstacle o at j·O + o, then the pairs).
void sample_violations(const Group& g, const double* x, double margin, std::vector<double>& out) {
  const int R = g.robot_count(), O = static_cast<int>(g.obstacles().size());
  auto position = [&](int j) {
    const RobotModel& m = *g.robot(j).model;
    return std::pair{x[g.state_offset(j) + m.position_x_index()], x[g.state_offset(j) + m.position_y_index()]};
  };
  out.resize(g.constraint_count());
  for (int j = 0; j < R; ++j) {
    const auto [px, py] = position(j);
    for (int o = 0; o < O; ++o) {
      const CircularObstacle& ob = g.obstacles()[o];
      out[j * O + o] = ob.radius + margin - std::hypot(px - ob.x, py - ob.y);
    }
  }
  for (std::size_t q = 0; q < g.pairs().size(); ++q) {
    const auto [j, l] = g.pairs()[q];
    const auto [ax, ay] = position(j);
    const auto [bx, by] = position(l);
    out[R * O + static_cast<int>(q)] = g.min_distance() + margin - std::hypot(ax - bx, ay - by);
  }
}

// The dip's time and depth from the parabola through the samples around sample i, the largest
// violation of constraint c in its interval (kept at the sample where the parabola does not rise).
void refine_dip(const Trajectory& replay, const std::vector<std::vector<double>>& v, int i, int c, IntervalDip& d) {
  const int rows = static_cast<int>(replay.rows.size());
  if (i <= 0 || i + 1 >= rows) return;
  const double t0 = replay.rows[i - 1][0], t1 = replay.rows[i][0], t2 = replay.rows[i + 1][0];
  const double f0 = v[i - 1][c], f1 = v[i][c], f2 = v[i + 1][c];
  const double den = (t0 - t1) * (t0 - t2) * (t1 - t2);
  if (!(std::abs(den) > 0.0)) return;
  const double A = (t2 * (f1 - f0) + t1 * (f0 - f2) + t0 * (f2 - f1)) / den;
  const double B = (t2 * t2 * (f0 - f1) + t1 * t1 * (f2 - f0) + t0 * t0 * (f1 - f2)) / den;
  if (!(A < 0.0)) return;
  const double tv = std::clamp(-B / (2.0 * A), t0, t2);
  const double fv = f1 + A * (tv - t1) * (tv - t1) + (2.0 * A * t1 + B) * (tv - t1);
  if (fv >= f1) {
    d.t = tv;
    d.violation = fv;
  }
}

}  // namespace

std::vector<IntervalDip> interval_dips(const Problem& p, const Trajectory& replay, int N, double t_f, double margin,
                                       double threshold, const std::vector<double>& fractions) {
  const Group& g = p.group;
  const int P = g.constraint_count();
  const int rows = static_cast<int>(replay.rows.size());
  if (rows < 3 || N <= 0 || !(t_f > 0.0) || P == 0) return {};
  std::vector<std::vector<double>> v(rows);
  for (int i = 0; i < rows; ++i) sample_violations(g, replay.rows[i].data() + 1, margin, v[i]);
  const double dt = t_f / N;
  const bool uniform = fractions.empty() || static_cast<int>(fractions.size()) != N;
  std::vector<double> node(N + 1, t_f);  // a non-uniform grid's node times
  if (!uniform) {
    node[0] = 0.0;
    for (int k = 0; k < N; ++k) node[k + 1] = node[k] + t_f * fractions[k];
  }
  const auto interval_of = [&](double t) {
    if (uniform) return std::clamp(static_cast<int>(t / dt), 0, N - 1);
    return std::clamp(static_cast<int>(std::upper_bound(node.begin(), node.end(), t) - node.begin()) - 1, 0, N - 1);
  };
  // Per (interval, constraint): the sample of the largest violation.
  std::vector<int> best(static_cast<std::size_t>(N) * P, -1);
  for (int i = 0; i < rows; ++i) {
    const int k = interval_of(replay.rows[i][0]);
    for (int c = 0; c < P; ++c) {
      int& b = best[static_cast<std::size_t>(k) * P + c];
      if (v[i][c] > threshold && (b < 0 || v[i][c] > v[b][c])) b = i;
    }
  }
  std::vector<IntervalDip> out;
  for (int k = 0; k < N; ++k)
    for (int c = 0; c < P; ++c) {
      const int i = best[static_cast<std::size_t>(k) * P + c];
      if (i < 0) continue;
      IntervalDip d{k, c, replay.rows[i][0], 0.0, v[i][c]};
      refine_dip(replay, v, i, c, d);
      d.fraction = uniform ? std::clamp(d.t / dt - k, 0.0, 1.0)
                           : std::clamp((d.t - node[k]) / (node[k + 1] - node[k]), 0.0, 1.0);
      out.push_back(d);
    }
  return out;
}

namespace {

// The check points of `constraint` in `interval`.
int points_of(const std::vector<CheckPoint>& points, int interval, int constraint) {
  int n = 0;
  for (const CheckPoint& c : points) n += c.interval == interval && c.constraint == constraint;
  return n;
}

}  // namespace

std::vector<CheckPoint> densified(const std::vector<CheckPoint>& current, const std::vector<IntervalDip>& near,
                                  int density, int intervals) {
  std::vector<CheckPoint> out = current;
  for (const IntervalDip& d : near)
    // The interval and its neighbours: a contact arc that the next solve moves by a little.
    for (int k = std::max(0, d.interval - 1); k <= std::min(intervals - 1, d.interval + 1); ++k)
      for (int i = 1; i < 2 * density; ++i)
        if (i != density) out.push_back({k, static_cast<double>(i) / (2 * density), d.constraint});
  std::sort(out.begin(), out.end());
  // A coarser density's fractions are among a finer one's (powers of two): merge equal ones.
  std::vector<CheckPoint> unique;
  for (const CheckPoint& c : out)
    if (unique.empty() || unique.back().interval != c.interval || unique.back().constraint != c.constraint ||
        std::abs(c.fraction - unique.back().fraction) > 1e-12)
      unique.push_back(c);
  // Sorted by (interval, fraction, constraint), so that one integration serves a fraction's points.
  std::sort(unique.begin(), unique.end());
  return unique;
}

Eigen::VectorXd hard_coarse_start(const Problem& problem, const ShootingTranscription& coarse, const Eigen::VectorXd& zc,
                                  const HardOptions& options, WorkerPool* pool, const StopRequest& stop,
                                  double* seconds, int* restoration_failures) {
  const auto t0 = std::chrono::steady_clock::now();
  TranscriptionSettings hard_coarse = coarse.settings();
  hard_coarse.mode = ConstraintMode::kHard;
  hard_coarse.margin = options.margin;
  hard_coarse.check_points.clear();
  const NlpSolution h = solve_on_working_set(problem, hard_coarse, zc, options.nlp, pool, stop, StartKind::kWarm);
  if (seconds) *seconds += seconds_since(t0);
  if (restoration_failures && h.status == NlpStatus::kRestorationFailure) ++*restoration_failures;
  return h.converged() && h.z.size() == zc.size() ? h.z : zc;
}

StartResult tighten_hard(const Problem& p, const StartGuess& candidate, StartResult out, const HardOptions& options,
                         WorkerPool* pool, const StopRequest& stop, const RefineProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const double first_seconds = out.nlp.seconds;
  int rounds = 0, solves = 0, failures = out.restoration_failures + (out.nlp.status == NlpStatus::kRestorationFailure);
  const double hard_before = out.hard_seconds;
  // First the grid: intervals split where constraints are active or the control switches.
  out = refine_mesh(p, candidate, std::move(out), options, pool, stop, &failures, progress);
  out.feasible = out.reached && hard_violation(p, out.verification) <= kHardClearanceTolerance;
  // Round 1 checks every constraint that comes near its bound at 4 times the density (the sagitta,
  // ∝ spacing², falls 16-fold); later rounds check the dips left at 16 times, and a dip left where
  // its constraint already has the finest density becomes the margin. (Measured on the paper's
  // problem, N = 80: density 8 at once ends the first re-solve 0.3 s of t_f away, in another basin;
  // 2 then 4 leaves 2e-4 for the margin. On the eight-robot circle a second pair dips where the
  // first met (3.2e-5 at density 4): a margin on every row for it cost two solves and 27 s, where a
  // third check round costs one.)
  constexpr int kDensities[] = {4, 16};
  constexpr int kFinestPoints = 2 * kDensities[1] - 2;  // an interval's points of one constraint at the finest
  constexpr int kCheckRounds = 3;
  int margin_rounds = 0;
  // A refined mesh goes through the same rounds. Its margin used to come at once (the dips there
  // are 16 times smaller: the paper's problem 4.6e-5, a margin of 1.1× that cost t_f 1.3e-4), but
  // where two robots pass a gap exactly d wide side by side, a margin on every row pushes them
  // apart: the four-robot gap swap ended at t_f 1.84079 after two margins, 0.38 % above the
  // N = 400 reference, and at 1.83375 after check-point rounds (docs/results.md).
  while (!(stop && stop())) {
    const Verification& v = out.verification;
    if (!(v.simulated && v.terminal_error < p.cost.epsilon && out.nlp.converged())) break;
    TranscriptionSettings ts = out.transcription;
    const std::vector<IntervalDip> dips =
        interval_dips(p, v.trajectory, ts.intervals, v.t_f, ts.margin, 0.5 * kHardClearanceTolerance,
                      ts.interval_fractions);
    if (dips.empty()) break;
    double worst = 0.0;
    for (const IntervalDip& d : dips) worst = std::max(worst, d.violation);
    std::vector<IntervalDip> coarse;  // the dips whose constraint is not at the finest density there
    for (const IntervalDip& d : dips)
      if (points_of(ts.check_points, d.interval, d.constraint) < kFinestPoints) coarse.push_back(d);
    // Check rounds first; once a margin has come, only margins.
    const bool check = margin_rounds == 0 && (rounds == 0 || (rounds < kCheckRounds && !coarse.empty()));
    if (check) {
      // Near its bound: within twice the worst dip (the contact arcs, where the next dips appear).
      const std::vector<IntervalDip> near =
          rounds == 0 ? interval_dips(p, v.trajectory, ts.intervals, v.t_f, ts.margin, -2.0 * worst, ts.interval_fractions)
                      : coarse;
      ts.check_points = densified(ts.check_points, near, kDensities[rounds == 0 ? 0 : 1], ts.intervals);
    } else {
      if (out.feasible || margin_rounds >= options.margin_rounds) break;
      ++margin_rounds;
      ts.margin += 1.1 * worst;
    }
    ++rounds;
    ++solves;
    const Eigen::VectorXd last = out.nlp.z;
    StartResult next = solve_hard(p, candidate, ts, last, options, pool, stop, StartKind::kResume, &out);
    failures += next.nlp.status == NlpStatus::kRestorationFailure;
    say_solve(p, progress,
              check ? "check-point round " + std::to_string(rounds) + " (" + std::to_string(ts.check_points.size()) + " points)"
                    : "margin " + number_text(ts.margin),
              next);
    if (!next.reached && out.reached) break;  // keep the last that reached the targets
    next.mesh_rounds = out.mesh_rounds;
    next.mesh_seconds = out.mesh_seconds;
    out = std::move(next);
  }
  out.hard_rounds = solves;
  out.check_points = static_cast<int>(out.transcription.check_points.size());
  out.restoration_failures = failures;
  out.hard_seconds = hard_before + first_seconds + seconds_since(t0);
  return out;
}

}  // namespace ocp_group

namespace ocp_group {

namespace {

// A feasible winner is passed over for a soft finalist this much (relative) better.
constexpr double kFallbackGain = 0.01;
// The fallback's hard solves' time limit, relative to the soft solve they start from, and its floor.
constexpr double kFallbackTimeRatio = 3.0, kFallbackLeastSeconds = 10.0;

bool breaks_tolerance(const StartResult& s) {
  return s.finalist && s.reached && s.verification.simulated && s.verification.constraints.violated() && s.nlp.z.size() > 0;
}

// The hard problem did not end inside the constraints (at 32 robots it stopped at IPOPT's limit):
// the soft problem with heavier weights (weighted_fallback.hpp), the first factor from the soft
// optimum, each next from the last, appended to `tried` until one `keeps`. Returns its factor (0:
// none kept them).
double weighted_after_hard(const Problem& p, const StartResult& soft, const std::function<bool(const StartResult&)>& keeps,
                           WorkerPool* pool, const StopRequest& stop, const RefineProgress& progress,
                           std::vector<StartResult>& tried) {
  for (std::size_t i = 0; i < std::size(kFallbackWeightFactors) && !(stop && stop()); ++i) {
    const double f = kFallbackWeightFactors[i];
    StartResult w = weighted_soft_solve(p, i == 0 ? soft : tried.back(), f, pool, stop);
    say_solve(p, progress, "the hard problem did not keep the constraints: soft solve with the weights a, b times " +
                               number_text(f), w);
    const bool reached = w.reached, kept = keeps(w);
    tried.push_back(std::move(w));
    if (kept) return f;
    if (!reached) break;
  }
  return 0.0;
}

}  // namespace

int fallback_start(const RefinementReport& report) {
  if (report.winner < 0) return -1;
  const StartResult& w = report.starts[report.winner];
  if (!w.feasible) return breaks_tolerance(w) ? report.winner : -1;
  // The winner keeps the constraints: a finalist that reached the targets with a J more than 1 %
  // lower, but broke the tolerance, is the better way to a trajectory that keeps them (a 32-robot
  // obstacle field: keep_left J = 5.576 cut an obstacle by 0.056, the feasible winner had 6.694).
  int best = -1;
  for (int i = 0; i < static_cast<int>(report.starts.size()); ++i) {
    const StartResult& s = report.starts[i];
    if (!breaks_tolerance(s) || !(s.verification.J < w.verification.J * (1.0 - kFallbackGain))) continue;
    if (best < 0 || s.verification.J < report.starts[best].verification.J) best = i;
  }
  return best;
}

bool hard_from_soft(const Problem& p, RefinementReport& report, const StopRequest& stop,
                    const RefineProgress& progress) {
  if (!p.refine.hard_fallback || report.mode != ConstraintMode::kSoft || report.winner < 0) return false;
  const int from = fallback_start(report);
  if (from < 0) return false;
  const StartResult& soft = report.starts[from];
  const bool beside = from != report.winner;  // the winner keeps the constraints; `soft` is better
  if (stop && stop()) return false;
  const auto t0 = std::chrono::steady_clock::now();
  WorkerPool pool(std::max(1, p.optimizer.resolved_threads()));
  TranscriptionSettings ts = soft.transcription;
  ts.mode = ConstraintMode::kHard;
  ts.check_points.clear();
  const StartGuess candidate{soft.nlp.route + "_hard", soft.nlp.search_value, soft.trajectory};
  // The fallback is there to keep the constraints, not to win the last 0.1 % of t_f: it stays on
  // the soft solution's grid (check points where the replay dips) and skips the mesh refinement,
  // which costs a solve on a grid about twice as fine (the paper's problem: 80 -> 161 intervals).
  HardOptions options = p.refine.hard_options();
  options.mesh_rounds = 0;
  // Each hard solve of the fallback may take kFallbackTimeRatio times the soft solve it starts from
  // (at least kFallbackLeastSeconds): where hard iterations cost several times the soft ones, a
  // hard solve that does not converge soon will not (32 robots: soft 36 iterations in 5.5 s; hard
  // 78 iterations of 0.8 s up to IPOPT's 60 s limit, ending 0.7 inside an obstacle), and the
  // weighted soft solves after it are the better use of the time.
  options.nlp.max_seconds =
      std::min(options.nlp.max_seconds, std::max(kFallbackLeastSeconds, kFallbackTimeRatio * soft.nlp.seconds));
  if (progress)
    progress(beside ? "the soft optimum of " + soft.nlp.route + " (J = " + number_text(soft.verification.J) +
                          ") beats the winner that keeps the constraints (J = " +
                          number_text(report.starts[report.winner].verification.J) +
                          ") but breaks the tolerance: solving the hard problem from it on " + std::to_string(ts.intervals) +
                          " intervals"
                    : "the soft optimum breaks the constraint tolerance: solving the hard problem from it on " +
                          std::to_string(ts.intervals) + " intervals");
  // Hot: the soft optimum of this grid lies within the penalties' cut of the hard one. A barrier
  // starting at 1e-3 over 10^4 inequality rows pushed field_08_2's t_f from 3.04 to 4.30 before
  // it came back: 115 iterations, against 30 from 1e-6 (the same t_f to 1e-5).
  StartResult r = solve_hard(p, candidate, ts, soft.nlp.z, options, &pool, stop, StartKind::kHot);
  say_solve(p, progress, "hard solve from the soft optimum", r);
  r.hard_seconds = 0.0;
  r = tighten_hard(p, candidate, std::move(r), options, &pool, stop, progress);
  r.hard_seconds = seconds_since(t0);
  r.finalist = true;
  r.screen.status = NlpStatus::kNotRun;
  r.screen.route = r.nlp.route;
  const double to_beat = beside ? report.starts[report.winner].verification.J : std::numeric_limits<double>::infinity();
  const auto keeps = [&](const StartResult& s) {
    return s.feasible && !s.verification.constraints.violated() && s.verification.J < to_beat;
  };
  std::vector<StartResult> tried;
  tried.push_back(std::move(r));
  const bool hard_kept = keeps(tried.back());
  const double factor = hard_kept ? 0.0 : weighted_after_hard(p, soft, keeps, &pool, stop, progress, tried);
  const bool kept = hard_kept || factor > 0.0;
  for (StartResult& t : tried) report.starts.push_back(std::move(t));
  report.fallback_tried = true;
  if (kept) {
    report.hard_fallback = true;
    report.fallback_weight_factor = factor;
    report.soft_winner = from;
    report.winner = static_cast<int>(report.starts.size()) - 1;
  }
  report.seconds += seconds_since(t0);
  return true;
}

}  // namespace ocp_group
