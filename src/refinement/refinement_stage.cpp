#include "ocp_group/refinement/refinement_stage.hpp"

#include "ocp_group/refinement/hard_refinement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <set>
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

// A warm start's point on the transcription being solved (a solution of a nearby problem).
using WarmStart = std::function<Eigen::VectorXd(const ShootingTranscription&)>;

// One solve of `ts`, warm from `warm` or cold from the candidate's trajectory, replayed by CVODE.
StartResult solve_verified(const Problem& p, const StartGuess& candidate, const TranscriptionSettings& ts,
                            const WarmStart& warm, const RefineSettings& settings, WorkerPool* pool,
                            const StopRequest& stop) {
  StartResult out;
  ShootingTranscription tr(p, ts);
  tr.use_pool(pool);
  const Eigen::VectorXd start = warm ? warm(tr) : guess_from_trajectory(tr, candidate.trajectory);
  out.nlp = solve_transcription(tr, start, settings, stop, warm ? StartKind::kWarm : StartKind::kCold);
  out.nlp.route = candidate.route;
  out.nlp.search_value = candidate.search_value;
  out.transcription = ts;
  if (out.nlp.z.size() != tr.variable_count()) out.nlp.z = start;
  out.trajectory = trajectory_of(tr, out.nlp.z);
  const Evaluation nlp_value = reached_evaluation(p, out.nlp.t_f, out.nlp.p_phi, out.nlp.p_chi);
  out.verification = verify_controls(p, *recorded_controls(out.trajectory), nlp_value);
  const Verification& v = out.verification;
  const bool reached = v.simulated && v.terminal_error < p.cost.epsilon;
  out.reached = reached && out.nlp.converged;
  // Soft: the penalties may trade a little clearance for time, within the problem's tolerance.
  out.feasible = reached && (ts.mode == ConstraintMode::kSoft ? !v.constraints.violated() : worst_violation(p, v) <= 0.0);
  return out;
}

}  // namespace

std::vector<StartGuess> candidates_from_archive(const ShootingEvaluator& evaluator,
                                                        const std::vector<RouteArchive::Entry>& entries) {
  std::vector<StartGuess> out;
  auto scratch = evaluator.make_scratch();
  for (const RouteArchive::Entry& e : entries) {
    StartGuess c{e.route, e.value, {}};
    evaluator.evaluate({e.q.data(), static_cast<std::size_t>(e.q.size())}, *scratch, &c.trajectory);
    out.push_back(std::move(c));
  }
  return out;
}

namespace {

// The controls that carry robot j from x_a to x_b in time h, in the least-squares sense of one
// midpoint step (h·f(x_mid, u) ≈ x_b − x_a), clipped to the bounds: a few Gauss–Newton steps from
// the middle of the box, damped so that a direction the controls cannot move keeps its value.
Eigen::VectorXd fit_controls(const RobotModel& model, const Eigen::VectorXd& x_a, const Eigen::VectorXd& x_b,
                             double h, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  const Eigen::VectorXd x_mid = 0.5 * (x_a + x_b), dx = x_b - x_a;
  Eigen::VectorXd u = 0.5 * (lower + upper), f(model.state_size());
  Eigen::MatrixXd A, B;
  for (int it = 0; it < 4; ++it) {
    model.dynamics(x_mid.data(), u.data(), f.data());
    model.jacobians(x_mid.data(), u.data(), A, B);
    const Eigen::VectorXd r = h * f - dx;
    const Eigen::MatrixXd hB = h * B;
    const Eigen::MatrixXd normal = hB.transpose() * hB + 1e-9 * Eigen::MatrixXd::Identity(u.size(), u.size());
    u = (u - normal.ldlt().solve(hB.transpose() * r)).cwiseMax(lower).cwiseMin(upper);
  }
  return u;
}

}  // namespace

std::vector<StartGuess> straight_line_candidates(const Problem& p, double t_f, bool priorities) {
  const Group& g = p.group;
  const int R = g.robot_count(), n = g.state_size(), m = g.control_size(), samples = 40;
  const Eigen::VectorXd x0 = g.initial_state(), xf = g.target_state();
  const Eigen::VectorXd ul = g.control_lower(), uu = g.control_upper();
  // A pattern gives each robot a side to bend to (+1 left, −1 right, 0 straight) and a pace: the
  // fraction of t_f in which it covers its line (then holds at its target).
  struct Pattern {
    std::string name;
    std::vector<double> side, pace;
  };
  std::vector<Pattern> patterns = {{"keep_left", std::vector<double>(R, 1.0), std::vector<double>(R, 1.0)},
                                   {"keep_right", std::vector<double>(R, -1.0), std::vector<double>(R, 1.0)}};
  if (priorities && R >= 2)
    for (int j = 0; j < R; ++j) {
      // Who yields: robot j drives straight through in 2/3 of the time, the others keep left behind it.
      Pattern q{"priority_" + g.robot(j).name, std::vector<double>(R, 1.0), std::vector<double>(R, 1.0)};
      q.side[j] = 0.0;
      q.pace[j] = 2.0 / 3.0;
      patterns.push_back(std::move(q));
    }
  std::vector<StartGuess> out;
  for (const Pattern& pattern : patterns) {
    StartGuess c{pattern.name, std::numeric_limits<double>::quiet_NaN(), {}};
    c.trajectory.state_size = n;
    c.trajectory.control_size = m;
    // States along the bent lines, through the models' path_state (headings along the travel).
    std::vector<Eigen::VectorXd> states(samples + 1, Eigen::VectorXd(n));
    for (int i = 0; i <= samples; ++i) {
      for (int j = 0; j < g.robot_count(); ++j) {
        const RobotModel& model = *g.robot(j).model;
        const int off = g.state_offset(j), ix = model.position_x_index(), iy = model.position_y_index();
        const double time_fraction = static_cast<double>(i) / samples, s = std::min(1.0, time_fraction / pattern.pace[j]);
        const double ds = time_fraction < pattern.pace[j] ? 1.0 / (pattern.pace[j] * t_f) : 0.0;  // ds/dt
        const double ax = x0[off + ix], ay = x0[off + iy];
        const double dx = xf[off + ix] - ax, dy = xf[off + iy] - ay, len = std::hypot(dx, dy);
        // Offset along the left normal of the direction of travel, half the robots' distance d mid-way.
        const double nx = len > 0.0 ? -dy / len : 0.0, ny = len > 0.0 ? dx / len : 0.0;
        const double amplitude = pattern.side[j] * 0.5 * g.min_distance();
        const double bend = amplitude * std::sin(std::numbers::pi * s);
        const double dbend = amplitude * std::numbers::pi * std::cos(std::numbers::pi * s);
        const double px = ax + s * dx + nx * bend, py = ay + s * dy + ny * bend;
        const double vx = (dx + nx * dbend) * ds, vy = (dy + ny * dbend) * ds;
        Eigen::Ref<Eigen::VectorXd> xj = states[i].segment(off, model.state_size());
        if (i == 0) xj = x0.segment(off, model.state_size());
        else if (s >= 1.0) xj = xf.segment(off, model.state_size());
        else model.path_state(x0.data() + off, px, py, vx, vy, xj.data());
      }
    }
    for (int i = 0; i <= samples; ++i) {
      std::vector<double> row(1 + n + m);
      row[0] = t_f * i / samples;
      for (int k = 0; k < n; ++k) row[1 + k] = states[i][k];
      const int a = std::min(i, samples - 1);  // the last sample repeats the last control
      for (int j = 0; j < g.robot_count(); ++j) {
        const RobotModel& model = *g.robot(j).model;
        const int off = g.state_offset(j), ns = model.state_size(), cu = g.control_offset(j), ms = model.control_size();
        const Eigen::VectorXd u = fit_controls(model, states[a].segment(off, ns), states[a + 1].segment(off, ns),
                                               t_f / samples, ul.segment(cu, ms), uu.segment(cu, ms));
        for (int k = 0; k < ms; ++k) row[1 + n + cu + k] = u[k];
      }
      c.trajectory.rows.push_back(std::move(row));
    }
    out.push_back(std::move(c));
  }
  return out;
}

int screening_intervals(const Problem& p, const RefineSettings& settings) {
  if (settings.screen_intervals > 0) return settings.screen_intervals;
  const int N = settings.transcription.intervals, base = std::min(N, std::max(10, N / 4));
  const Group& g = p.group;
  double feature = std::numeric_limits<double>::infinity(), longest = 0.0;
  for (const CircularObstacle& o : g.obstacles()) feature = std::min(feature, o.radius);
  if (!g.pairs().empty() && g.min_distance() > 0.0) feature = std::min(feature, 0.5 * g.min_distance());
  for (int j = 0; j < g.robot_count(); ++j) {
    const RobotModel& m = *g.robot(j).model;
    const Robot& r = g.robot(j);
    longest = std::max(longest, std::hypot(r.target[m.position_x_index()] - r.initial[m.position_x_index()],
                                           r.target[m.position_y_index()] - r.initial[m.position_y_index()]));
  }
  if (!std::isfinite(feature) || feature <= 0.0 || longest <= 0.0) return base;
  // Covering its line (plus a quarter for detours) in n intervals of `substeps` RK4 steps, a robot
  // moves 1.25·D/(substeps·n) per step; half the feature at most, or the coarse penalty quadrature
  // steps over small obstacles and ranks the routes wrongly (measured on random layouts with
  // radii ≈ 0.5: N = 20 picked J = 1.66 where 30 found 1.50, the full grid's best).
  const double per_step = 0.5 * feature;
  const double needed = std::ceil(1.25 * longest / (settings.transcription.substeps * per_step));
  return static_cast<int>(std::min<double>(N, std::max<double>(base, needed)));
}

RefinementReport refine_candidates(const Problem& problem, const std::vector<StartGuess>& candidates,
                                   const RefineSettings& settings, const StopRequest& stop) {
  const auto start = std::chrono::steady_clock::now();
  const bool hard = settings.transcription.mode == ConstraintMode::kHard;
  const int screen_intervals = screening_intervals(problem, settings);
  const bool screen = screen_intervals < settings.transcription.intervals;
  RefinementReport report;
  report.ran = true;
  report.mode = settings.transcription.mode;
  report.intervals = settings.transcription.intervals;
  report.screen_intervals = screen ? screen_intervals : 0;
  WorkerPool pool(std::max(1, problem.optimizer.resolved_threads()));
  const auto stopped = [&] { return stop && stop(); };
  const int count = static_cast<int>(candidates.size());
  report.starts.resize(count);
  for (int i = 0; i < count; ++i) {
    StartResult& r = report.starts[i];
    r.screen.status = r.nlp.status = "not_run";
    r.screen.route = r.nlp.route = candidates[i].route;
    r.screen.search_value = r.nlp.search_value = candidates[i].search_value;
  }
  // What the full grid starts from: the screened solution where there is one.
  std::vector<StartGuess> from = candidates;
  std::vector<int> order;  // the full grid's order of candidates
  std::vector<std::unique_ptr<ShootingTranscription>> screened_on(count);  // each start's coarse grid
  const auto screen_key = [&](const NlpSolution& r) { return r.J; };
  if (screen) {
    // The soft objective ranks the basins in either mode: its solves are smooth and short, where the
    // hard mode's active sets cost several times the iterations (measured: 35 against 80 per start).
    TranscriptionSettings coarse = settings.transcription;
    coarse.intervals = screen_intervals;
    coarse.mode = ConstraintMode::kSoft;
    coarse.margin = 0.0;
    RefineSettings screening = settings;
    screening.tolerance = std::max(settings.tolerance, 1e-4);  // ranks basins; the full grid converges
    std::vector<int> failed;
    for (int i = 0; i < count && !stopped(); ++i) {
      screened_on[i] = std::make_unique<ShootingTranscription>(problem, around(coarse, candidates[i].trajectory));
      ShootingTranscription& tr = *screened_on[i];
      tr.use_pool(&pool);
      NlpSolution& r = report.starts[i].screen;
      r = solve_transcription(tr, guess_from_trajectory(tr, candidates[i].trajectory), screening, stop);
      r.route = candidates[i].route;
      r.search_value = candidates[i].search_value;
      if (r.converged && r.z.size() == tr.variable_count()) {
        from[i].trajectory = trajectory_of(tr, r.z);
        order.push_back(i);
      } else {
        failed.push_back(i);
      }
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return screen_key(report.starts[a].screen) < screen_key(report.starts[b].screen); });
    order.insert(order.end(), failed.begin(), failed.end());  // from their own guesses, as a last resort
  } else {
    for (int i = 0; i < count; ++i) order.push_back(i);
  }
  const double best_screened = screen && !order.empty() && report.starts[order[0]].screen.converged
                                   ? screen_key(report.starts[order[0]].screen)
                                   : std::numeric_limits<double>::infinity();
  int feasible_count = 0;
  bool any_feasible = false;
  // A converged start that reaches the targets is a local optimum of the problem asked for, even
  // when (soft) its penalties cut a corner beyond the tolerance.
  bool any_reached = false;
  std::set<std::string> feasible_routes;  // route classes of the feasible finalists
  std::vector<double> feasible_screened;  // their screened values
  for (int i : order) {
    if (stopped()) break;
    const NlpSolution& sc = report.starts[i].screen;
    if (screen && any_reached) {
      // Enough feasible finalists, or this one's basin is clearly worse than one that reached the
      // targets (an infeasible finalist does not take a finalist's place; while nothing has
      // reached the targets every screened start gets its turn).
      if (feasible_count >= settings.finalists || !sc.converged ||
          screen_key(sc) > best_screened * (1.0 + settings.finalist_gap))
        break;
    }
    // Two starts that screened into one route class converge to one local optimum, and two whose
    // screened values tie to the screening's tolerance (1e-4) are, in practice, mirror images of one
    // optimum (the paper's layout is point-symmetric): one is enough.
    const std::string route = sc.converged ? route_class(problem.group, from[i].trajectory) : std::string();
    if (sc.converged && feasible_routes.count(route)) continue;
    if (sc.converged && std::any_of(feasible_screened.begin(), feasible_screened.end(), [&](double v) {
          return std::abs(v - screen_key(sc)) <= 1e-4 * std::abs(v);
        }))
      continue;
    NlpSolution screened = std::move(report.starts[i].screen);
    TranscriptionSettings ts = around(settings.transcription, from[i].trajectory);
    WarmStart warm;  // empty: cold, from the candidate's trajectory
    double hard_seconds = 0.0;
    int restoration_failures = 0;
    if (screened.converged) {
      const ShootingTranscription& coarse = *screened_on[i];
      Eigen::VectorXd zc = screened.z;
      if (hard) zc = hard_coarse_start(problem, coarse, zc, settings, &pool, stop, &hard_seconds, &restoration_failures);
      warm = [on = screened_on[i].get(), zc](const ShootingTranscription& fine) { return prolong(*on, zc, fine); };
    }
    StartResult r = solve_verified(problem, from[i], ts, warm, settings, &pool, stop);
    if (hard) {
      r.hard_seconds = hard_seconds;
      r.restoration_failures = restoration_failures;
      r = tighten_hard(problem, from[i], std::move(r), settings, &pool, stop);
    }
    r.screen = std::move(screened);
    r.finalist = true;
    any_feasible = any_feasible || r.feasible;
    any_reached = any_reached || r.reached;
    feasible_count += r.feasible;
    if (r.feasible && !route.empty()) {
      feasible_routes.insert(route);
      feasible_screened.push_back(screen_key(r.screen));
    }
    report.starts[i] = std::move(r);
  }
  // The best feasible finalist; failing that, the best that reached the targets (its status will
  // say which constraint it violates): both are better answers than the search's.
  const auto verified_key = [&](const StartResult& r) { return hard ? r.verification.t_f : r.verification.J; };
  for (bool need_feasible : {true, false}) {
    for (int i = 0; i < count; ++i) {
      const StartResult& s = report.starts[i];
      if (!s.finalist || !(need_feasible ? s.feasible : s.reached)) continue;
      if (report.winner < 0 || verified_key(s) < verified_key(report.starts[report.winner])) report.winner = i;
    }
    if (report.winner >= 0) break;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ocp_group
