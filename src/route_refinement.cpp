#include "ocp_group/route_refinement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

namespace ocp_group {

std::vector<std::string> state_control_columns(const Group& group) {
  std::vector<std::string> cols;
  for (const Robot& r : group.robots())
    for (const std::string& s : r.model->state_names()) cols.push_back(r.name + "_" + s);
  for (const Robot& r : group.robots())
    for (const std::string& c : r.model->control_names()) cols.push_back(r.name + "_" + c);
  return cols;
}

Evaluation reached_evaluation(const Problem& problem, double t_f, double p_phi, double p_chi) {
  Evaluation e;
  e.status = EvaluationStatus::kEarlyStop;
  e.t_f = t_f;
  e.p_phi = p_phi;
  e.p_chi = p_chi;
  e.F = p_phi + p_chi;
  e.J = t_f + e.F;
  e.objective = problem.cost.objective == ObjectiveKind::kTime ? e.J : e.F;
  return e;
}

namespace {

// Clearances the hard mode must keep; the soft mode trades them against time by its weights.
double worst_violation(const Problem& p, const Verification& v) {
  double worst = 0.0;
  if (std::isfinite(v.min_obstacle_clearance)) worst = std::max(worst, -v.min_obstacle_clearance);
  if (std::isfinite(v.min_robot_distance)) worst = std::max(worst, p.group.min_distance() - v.min_robot_distance);
  return worst;
}

// The final-time bounds of a solve started from `guess`: wide, around its duration.
TranscriptionSettings around(const TranscriptionSettings& base, const Trajectory& guess) {
  TranscriptionSettings ts = base;
  const double t_guess = std::max(guess.rows.empty() ? 1.0 : guess.rows.back()[0], 1e-3);
  ts.t_f_lower = 1e-3 * t_guess;
  ts.t_f_upper = 20.0 * t_guess + 1.0;
  return ts;
}

// One solve of `ts` from z0 (from the candidate's trajectory if z0 is empty), replayed by CVODE.
RefinedStart solve_verified(const Problem& p, const RefinementCandidate& candidate, const TranscriptionSettings& ts,
                            const Eigen::VectorXd& z0, const RefineSettings& settings, WorkerPool* pool,
                            const StopRequest& stop) {
  RefinedStart out;
  ShootingTranscription tr(p, ts);
  tr.use_pool(pool);
  const Eigen::VectorXd start = z0.size() ? z0 : guess_from_trajectory(tr, candidate.trajectory);
  out.nlp = solve_transcription(tr, start, settings, stop);
  out.nlp.route = candidate.route;
  out.nlp.search_value = candidate.search_value;
  out.transcription = ts;
  if (out.nlp.z.size() != tr.variable_count()) out.nlp.z = start;
  out.trajectory = trajectory_of(tr, out.nlp.z);
  const Evaluation nlp_value = reached_evaluation(p, out.nlp.t_f, out.nlp.p_phi, out.nlp.p_chi);
  out.verification = verify_controls(p, *recorded_controls(out.trajectory), nlp_value);
  const Verification& v = out.verification;
  const bool reached = v.simulated && v.terminal_error < p.cost.epsilon;
  // Soft: the penalties may trade a little clearance for time, within the problem's tolerance.
  out.feasible = reached && (ts.mode == ConstraintMode::kSoft ? !v.constraints.violated() : worst_violation(p, v) <= 0.0);
  return out;
}

// Hard mode: while the continuous trajectory dips between the checked points, ask for more room
// and solve again from where the last solve ended.
RefinedStart push_out(const Problem& p, const RefinementCandidate& candidate, RefinedStart out,
                      const RefineSettings& settings, WorkerPool* pool, const StopRequest& stop) {
  for (int round = 0; round < settings.margin_rounds && !out.feasible && !(stop && stop()); ++round) {
    const Verification& v = out.verification;
    if (!(v.simulated && v.terminal_error < p.cost.epsilon && out.nlp.converged)) break;
    TranscriptionSettings ts = out.transcription;
    ts.margin += 1.1 * worst_violation(p, v);
    out = solve_verified(p, candidate, ts, out.nlp.z, settings, pool, stop);
  }
  return out;
}

}  // namespace

std::vector<RefinementCandidate> candidates_from_archive(const ShootingEvaluator& evaluator,
                                                        const std::vector<RouteArchive::Entry>& entries) {
  std::vector<RefinementCandidate> out;
  auto scratch = evaluator.make_scratch();
  for (const RouteArchive::Entry& e : entries) {
    RefinementCandidate c{e.route, e.value, {}};
    evaluator.evaluate({e.q.data(), static_cast<std::size_t>(e.q.size())}, *scratch, &c.trajectory);
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<RefinementCandidate> straight_line_candidates(const Problem& p, double t_f) {
  const Group& g = p.group;
  const int n = g.state_size(), m = g.control_size(), samples = 40;
  const Eigen::VectorXd x0 = g.initial_state(), xf = g.target_state();
  const Eigen::VectorXd u_mid = 0.5 * (g.control_lower() + g.control_upper());
  std::vector<RefinementCandidate> out;
  for (int side : {+1, -1}) {
    RefinementCandidate c{side > 0 ? "keep_left" : "keep_right", std::numeric_limits<double>::quiet_NaN(), {}};
    c.trajectory.state_size = n;
    c.trajectory.control_size = m;
    for (int i = 0; i <= samples; ++i) {
      const double s = static_cast<double>(i) / samples;
      std::vector<double> row(1 + n + m);
      row[0] = t_f * s;
      for (int k = 0; k < n; ++k) row[1 + k] = x0[k] + s * (xf[k] - x0[k]);
      for (int j = 0; j < g.robot_count(); ++j) {
        const int ix = 1 + g.state_offset(j) + g.robot(j).model->position_x_index();
        const int iy = 1 + g.state_offset(j) + g.robot(j).model->position_y_index();
        const double dx = xf[ix - 1] - x0[ix - 1], dy = xf[iy - 1] - x0[iy - 1], len = std::hypot(dx, dy);
        if (len <= 0.0) continue;
        const double bend = side * 0.5 * g.min_distance() * std::sin(std::numbers::pi * s);
        row[ix] += -dy / len * bend;  // the left normal of the direction of travel
        row[iy] += dx / len * bend;
      }
      for (int k = 0; k < m; ++k) row[1 + n + k] = u_mid[k];
      c.trajectory.rows.push_back(std::move(row));
    }
    out.push_back(std::move(c));
  }
  return out;
}

RefinementReport refine_candidates(const Problem& problem, const std::vector<RefinementCandidate>& candidates,
                                   const RefineSettings& settings, const StopRequest& stop) {
  const auto start = std::chrono::steady_clock::now();
  RefinementReport report;
  report.ran = true;
  report.mode = settings.transcription.mode;
  report.intervals = settings.transcription.intervals;
  WorkerPool pool(std::max(1, problem.optimizer.resolved_threads()));
  for (const RefinementCandidate& c : candidates) {
    if (stop && stop()) break;
    report.starts.push_back(
        solve_verified(problem, c, around(settings.transcription, c.trajectory), {}, settings, &pool, stop));
  }
  const bool hard = settings.transcription.mode == ConstraintMode::kHard;
  if (hard) {
    // Margins only for the fastest starts: in order of the NLP's t_f, until one keeps every clearance.
    std::vector<int> order(report.starts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    const auto t_f = [&](int i) { return report.starts[i].nlp.converged ? report.starts[i].nlp.t_f : 1e300; };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return t_f(a) < t_f(b); });
    for (int i : order) {
      if (report.starts[i].feasible) break;
      report.starts[i] = push_out(problem, candidates[i], std::move(report.starts[i]), settings, &pool, stop);
      if (report.starts[i].feasible) break;
    }
  }
  for (int i = 0; i < static_cast<int>(report.starts.size()); ++i) {
    const RefinedStart& s = report.starts[i];
    if (!s.feasible) continue;
    const auto key = [&](const RefinedStart& r) { return hard ? r.verification.t_f : r.verification.J; };
    if (report.winner < 0 || key(s) < key(report.starts[report.winner])) report.winner = i;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ocp_group
