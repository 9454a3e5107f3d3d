#include "ocp_group/refinement/hard_refinement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace ocp_group {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The verified full-grid solve of `ts` from z0 (warm), as the refinement stage's own.
StartResult solve_hard(const Problem& p, const StartGuess& candidate, const TranscriptionSettings& ts,
                       const Eigen::VectorXd& z0, const RefineSettings& settings, WorkerPool* pool,
                       const StopRequest& stop, StartKind kind = StartKind::kHot) {
  StartResult out;
  ShootingTranscription tr(p, ts);
  tr.use_pool(pool);
  out.nlp = solve_transcription(tr, z0, settings, stop, kind);
  out.nlp.route = candidate.route;
  out.nlp.search_value = candidate.search_value;
  out.transcription = ts;
  if (out.nlp.z.size() != tr.variable_count()) out.nlp.z = z0;
  out.trajectory = trajectory_of(tr, out.nlp.z);
  const Evaluation nlp_value = reached_evaluation(p, out.nlp.t_f, out.nlp.p_phi, out.nlp.p_chi);
  out.verification = verify_controls(p, *recorded_controls(out.trajectory), nlp_value);
  const Verification& v = out.verification;
  out.reached = v.simulated && v.terminal_error < p.cost.epsilon && out.nlp.converged;
  out.feasible = out.reached && hard_violation(p, v) <= kHardClearanceTolerance;
  return out;
}

}  // namespace

double hard_violation(const Problem& p, const Verification& v) {
  double worst = 0.0;
  if (std::isfinite(v.min_obstacle_clearance)) worst = std::max(worst, -v.min_obstacle_clearance);
  if (std::isfinite(v.min_robot_distance)) worst = std::max(worst, p.group.min_distance() - v.min_robot_distance);
  return worst;
}

std::vector<IntervalDip> interval_dips(const Problem& p, const Trajectory& replay, int N, double t_f, double margin,
                                       double threshold) {
  const Group& g = p.group;
  const int R = g.robot_count(), O = static_cast<int>(g.obstacles().size());
  const int P = R * O + static_cast<int>(g.pairs().size());
  const int rows = static_cast<int>(replay.rows.size());
  if (rows < 3 || N <= 0 || !(t_f > 0.0) || P == 0) return {};
  // violation[c] of sample i: required distance − distance.
  auto violations = [&](int i, std::vector<double>& out) {
    const double* x = replay.rows[i].data() + 1;
    auto position = [&](int j) {
      const RobotModel& m = *g.robot(j).model;
      return std::pair{x[g.state_offset(j) + m.position_x_index()], x[g.state_offset(j) + m.position_y_index()]};
    };
    out.resize(P);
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
  };
  std::vector<std::vector<double>> v(rows);
  for (int i = 0; i < rows; ++i) violations(i, v[i]);
  const double dt = t_f / N;
  // Per (interval, constraint): the sample of the largest violation.
  std::vector<int> best(static_cast<std::size_t>(N) * P, -1);
  for (int i = 0; i < rows; ++i) {
    const int k = std::clamp(static_cast<int>(replay.rows[i][0] / dt), 0, N - 1);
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
      if (i > 0 && i + 1 < rows) {
        // The parabola through the three samples around the maximum of the violation.
        const double t0 = replay.rows[i - 1][0], t1 = replay.rows[i][0], t2 = replay.rows[i + 1][0];
        const double f0 = v[i - 1][c], f1 = v[i][c], f2 = v[i + 1][c];
        const double den = (t0 - t1) * (t0 - t2) * (t1 - t2);
        if (std::abs(den) > 0.0) {
          const double A = (t2 * (f1 - f0) + t1 * (f0 - f2) + t0 * (f2 - f1)) / den;
          const double B = (t2 * t2 * (f0 - f1) + t1 * t1 * (f2 - f0) + t0 * t0 * (f1 - f2)) / den;
          if (A < 0.0) {
            const double tv = std::clamp(-B / (2.0 * A), t0, t2);
            const double fv = f1 + A * (tv - t1) * (tv - t1) + (2.0 * A * t1 + B) * (tv - t1);
            if (fv >= f1) {
              d.t = tv;
              d.violation = fv;
            }
          }
        }
      }
      d.fraction = std::clamp(d.t / dt - k, 0.0, 1.0);
      out.push_back(d);
    }
  return out;
}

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
                                  const RefineSettings& settings, WorkerPool* pool, const StopRequest& stop,
                                  double* seconds, int* restoration_failures) {
  const auto t0 = std::chrono::steady_clock::now();
  TranscriptionSettings hard_coarse = coarse.settings();
  hard_coarse.mode = ConstraintMode::kHard;
  hard_coarse.margin = settings.transcription.margin;
  hard_coarse.check_points.clear();
  ShootingTranscription tr(problem, hard_coarse);
  tr.use_pool(pool);
  const NlpSolution h = solve_transcription(tr, zc, settings, stop, StartKind::kWarm);
  if (seconds) *seconds += seconds_since(t0);
  if (restoration_failures && h.status == "restoration_failure") ++*restoration_failures;
  return h.converged && h.z.size() == zc.size() ? h.z : zc;
}

StartResult tighten_hard(const Problem& p, const StartGuess& candidate, StartResult out, const RefineSettings& settings,
                         WorkerPool* pool, const StopRequest& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const double first_seconds = out.nlp.seconds;
  int rounds = 0, solves = 0, failures = out.restoration_failures + (out.nlp.status == "restoration_failure");
  const double hard_before = out.hard_seconds;
  out.feasible = out.reached && hard_violation(p, out.verification) <= kHardClearanceTolerance;
  // Round 1 checks every constraint that comes near its bound at 4 times the density (the sagitta,
  // ∝ spacing², falls 16-fold), round 2 the ones still dipping at 16 times; a dip left after them
  // becomes the margin. (Measured on the paper's problem, N = 80: density 8 at once ends the
  // first re-solve 0.3 s of t_f away, in another basin; 2 then 4 leaves 2e-4 for the margin.)
  constexpr int kDensities[] = {4, 16};
  constexpr int kCheckRounds = 2;
  int margin_rounds = 0;
  while (!(stop && stop())) {
    const Verification& v = out.verification;
    if (!(v.simulated && v.terminal_error < p.cost.epsilon && out.nlp.converged)) break;
    TranscriptionSettings ts = out.transcription;
    const std::vector<IntervalDip> dips =
        interval_dips(p, v.trajectory, ts.intervals, v.t_f, ts.margin, 0.5 * kHardClearanceTolerance);
    if (dips.empty()) break;
    double worst = 0.0;
    for (const IntervalDip& d : dips) worst = std::max(worst, d.violation);
    if (rounds < kCheckRounds) {
      // Near its bound: within twice the worst dip (the contact arcs, where the next dips appear).
      const std::vector<IntervalDip> near =
          rounds == 0 ? interval_dips(p, v.trajectory, ts.intervals, v.t_f, ts.margin, -2.0 * worst) : dips;
      ts.check_points = densified(ts.check_points, near, kDensities[rounds], ts.intervals);
    } else {
      if (out.feasible || margin_rounds >= settings.margin_rounds) break;
      ++margin_rounds;
      ts.margin += 1.1 * worst;
    }
    ++rounds;
    ++solves;
    const Eigen::VectorXd last = out.nlp.z;
    StartResult next = solve_hard(p, candidate, ts, last, settings, pool, stop);
    failures += next.nlp.status == "restoration_failure";
    if (!next.reached && out.reached) break;  // keep the last that reached the targets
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

bool hard_from_soft(const Problem& p, RefinementReport& report, const StopRequest& stop) {
  if (!p.refine.hard_fallback || report.mode != ConstraintMode::kSoft || report.winner < 0) return false;
  const StartResult& soft = report.starts[report.winner];
  if (!soft.verification.simulated || !soft.verification.constraints.violated() || soft.nlp.z.size() == 0) return false;
  if (stop && stop()) return false;
  const auto t0 = std::chrono::steady_clock::now();
  WorkerPool pool(std::max(1, p.optimizer.resolved_threads()));
  TranscriptionSettings ts = soft.transcription;
  ts.mode = ConstraintMode::kHard;
  ts.check_points.clear();
  const StartGuess candidate{soft.nlp.route + "_hard", soft.nlp.search_value, soft.trajectory};
  StartResult r = solve_hard(p, candidate, ts, soft.nlp.z, p.refine, &pool, stop, StartKind::kWarm);
  r.hard_seconds = 0.0;
  r = tighten_hard(p, candidate, std::move(r), p.refine, &pool, stop);
  r.hard_seconds = seconds_since(t0);
  r.finalist = true;
  r.screen.status = "not_run";
  r.screen.route = r.nlp.route;
  const bool keeps = r.feasible && !r.verification.constraints.violated();
  report.starts.push_back(std::move(r));
  if (keeps) {
    report.hard_fallback = true;
    report.soft_winner = report.winner;
    report.winner = static_cast<int>(report.starts.size()) - 1;
  }
  report.seconds += seconds_since(t0);
  return true;
}

}  // namespace ocp_group
