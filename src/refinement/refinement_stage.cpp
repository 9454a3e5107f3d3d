#include "ocp_group/refinement/refinement_stage.hpp"

#include "ocp_group/refinement/hard_refinement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "ocp_group/support/process_pool.hpp"
#include "ocp_group/support/task_runner.hpp"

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
  const CostValue v = weighted_cost(problem.cost, t_f, 0.0, p_phi, p_chi);  // the targets reached: Σδ = 0
  e.p_phi = v.p_phi;
  e.p_chi = v.p_chi;
  e.F = v.F;
  e.J = v.J;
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

}  // namespace

// The Hessian keeps the blocks of robot pairs that start within 3·d of each other around an
// interval (ShootingTranscription::couple_only_near): robots farther apart have no pair term there
// unless the solve moves them 2·d closer, and their dense blocks are most of the linear solver's work
// in a big group (measured at 16 robots: MUMPS 40 % of a screening solve's time with every pair).
constexpr double kPairReach = 2.0;  // in units of d

void couple_near(ShootingTranscription& tr, const Eigen::VectorXd& z) {
  tr.couple_only_near(z, kPairReach * tr.problem().group.min_distance());
}

StartResult verified_start(const Problem& p, const TranscriptionSettings& ts, NlpSolution nlp) {
  StartResult out;
  out.nlp = std::move(nlp);
  out.transcription = ts;
  const ShootingTranscription tr(p, ts);
  out.trajectory = trajectory_of(tr, out.nlp.z);
  const Evaluation nlp_value = reached_evaluation(p, out.nlp.t_f, out.nlp.p_phi, out.nlp.p_chi);
  out.verification = verify_controls(p, *recorded_controls(out.trajectory), nlp_value);
  const Verification& v = out.verification;
  // The replay of the controls is the proof: an iterate IPOPT left at its time or iteration limit
  // whose replay reaches the targets is a verified trajectory too (its status says `solved`, not
  // `locally_optimal`), and counts as such, so that a large group does not go on to try every
  // screened start while its best finalists sit at the limit (16 robots: 8 finalists × 60 s).
  const bool reached = v.simulated && v.terminal_error < p.cost.epsilon;
  out.reached = reached;
  // Soft: the penalties may trade a little clearance for time, within the problem's tolerance.
  out.feasible = reached && (ts.mode == ConstraintMode::kSoft ? !v.constraints.violated() : worst_violation(p, v) <= 0.0);
  return out;
}

namespace {

// A hard full-grid solve from its coarse hard solution starts hot (IPOPT's barrier at 1e-6) when a
// point has at least this many constraint rows (robots·obstacles + pairs), warm (1e-3) below. The
// warm barrier's push over many rows inflates t_f before it can come back: the eight-robot circle
// (44 rows a point) stopped at IPOPT's 60 s limit at t_f = 5.98 against 2.2535 in 147 iterations
// hot; on the 4-robot layouts of the benchmark set (10-26 rows) hot took half the time, with the
// same J to 1e-4. With few rows the warm start's detour finds the better basin: the paper's problem
// (5 rows) hot ended at t_f = 1.79026 after the mesh and margin rounds, against 1.77942.
constexpr int kHotRowsPerPoint = 10;

StartKind start_kind(const ShootingTranscription& tr, bool warm) {
  if (!warm) return StartKind::kCold;
  const bool many_rows = tr.settings().mode == ConstraintMode::kHard && tr.rows().per_point >= kHotRowsPerPoint;
  return many_rows ? StartKind::kHot : StartKind::kWarm;
}

// One solve of `ts`, warm from `warm` or cold from the candidate's trajectory. The solution's z is
// the start when IPOPT returned none, so that it can always be replayed.
NlpSolution solve_nlp(const Problem& p, const StartGuess& candidate, const TranscriptionSettings& ts,
                      const WarmStart& warm, const RefineSettings& settings, WorkerPool* pool,
                      const StopRequest& stop) {
  ShootingTranscription tr(p, ts);
  tr.use_pool(pool);
  const Eigen::VectorXd start = warm ? warm(tr) : guess_from_trajectory(tr, candidate.trajectory);
  NlpSolution nlp;
  if (ts.mode == ConstraintMode::kHard) {  // on a working set of the hard rows (hard_refinement.hpp)
    TranscriptionSettings set = ts;
    nlp = solve_on_working_set(p, set, start, settings.nlp_options(), pool, stop, start_kind(tr, static_cast<bool>(warm)),
                               nullptr, nullptr, couple_near);
  } else {
    couple_near(tr, start);
    nlp = solve_transcription(tr, start, settings.nlp_options(), stop, start_kind(tr, static_cast<bool>(warm)));
  }
  nlp.route = candidate.route;
  nlp.search_value = candidate.search_value;
  if (nlp.z.size() != tr.variable_count()) nlp.z = start;
  return nlp;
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

std::string start_guesses_to_bytes(const std::vector<StartGuess>& guesses) {
  ByteWriter w;
  w.put(static_cast<long long>(guesses.size()));
  for (const StartGuess& g : guesses) {
    const Trajectory& t = g.trajectory;
    w.put(g.route).put(g.search_value);
    w.put(static_cast<long long>(t.state_size)).put(static_cast<long long>(t.control_size));
    w.put(static_cast<long long>(t.has_costates)).put(static_cast<long long>(t.rows.size()));
    for (const std::vector<double>& row : t.rows) w.put(row);
  }
  return w.take();
}

std::vector<StartGuess> start_guesses_from_bytes(const std::string& bytes) {
  ByteReader r(bytes);
  const long long n = r.integer();
  if (n < 0 || n > static_cast<long long>(bytes.size())) throw std::runtime_error("a start list record of " + std::to_string(n) + " starts");
  std::vector<StartGuess> out(static_cast<std::size_t>(n));
  for (StartGuess& g : out) {
    Trajectory& t = g.trajectory;
    g.route = r.text();
    g.search_value = r.real();
    t.state_size = static_cast<int>(r.integer());
    t.control_size = static_cast<int>(r.integer());
    t.has_costates = r.integer() != 0;
    const long long rows = r.integer();
    if (rows < 0 || rows > static_cast<long long>(bytes.size())) throw std::runtime_error("a start of " + std::to_string(rows) + " rows");
    t.rows.resize(static_cast<std::size_t>(rows));
    for (std::vector<double>& row : t.rows) row = r.reals();
  }
  if (!r.done()) throw std::runtime_error("a start list record has trailing bytes");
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
  // Where the rule asks for the full grid or more, half of it still ranks the routes: on the three
  // layouts of the benchmark and held-out sets it left unscreened (16–32 robots, radii down to
  // 0.5), screening 40 of 80 intervals picked starts that converged to J 1.0–4.4 % lower, in 13 s
  // instead of 189 (16 robots) and 64 instead of 86 (32); doubling the substeps on those 40, so
  // that the step is the full grid's, picked the same starts for 1.4 times the screening time
  // (docs/performance.md, "Screening at half the grid where the feature rule asks for all of it").
  if (needed >= N && N / 2 >= std::max(2, base)) return N / 2;
  return static_cast<int>(std::min<double>(N, std::max<double>(base, needed)));
}

double start_estimate(const Problem& p, const Trajectory& guess) {
  if (guess.rows.empty()) return std::numeric_limits<double>::infinity();
  return guess.rows.back()[0] + p.cost.c * p.group.terminal_error_sum(guess.rows.back().data() + 1);
}

namespace {

// A screened solution that ranks its basin: converged, or stopped at IPOPT's time or iteration limit
// with its defects closed to 1e-3 (at 32 robots every screened start stopped at the 60 s limit after
// 155–176 iterations, and without this the screening went past its limit, since nothing had
// "converged").
bool usable(const NlpSolution& s) {
  return s.converged() || (at_limit(s.status) && s.constraint_violation <= 1e-3);
}

// Starts screened between two looks at the screening's limit: a fixed number, so that which starts
// are screened does not depend on how many processes screen them.
constexpr int kScreenRound = 4;

// Screened values this close (relative) are taken for mirror images of one optimum.
constexpr double kMirrorTie = 1e-3;

// The screening probes every start with refine.screen_probe_iterations, then solves again, with
// the full screening budget, the kReruns best by J of those the probe left unfinished. Simulated on
// the IPOPT traces of every screening solve of 17 layouts (2–16 robots): the winner stayed the one
// of the full screening on all eight of 8–16 robots, for 0–35 % less screening; probes of 30
// iterations lost field_08_2's winner (docs/performance.md). Ranking the unfinished with defects
// above 1e-2 last (as that simulation did) lost two held-out winners: at 40 iterations the later
// winner is often the one whose defects are still open. A rerun starts from the start's own guess,
// so that it is the very solve of a full screening.
constexpr int kReruns = 2;


double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// What every step of the stage shares: its inputs, the runner and the thread pool its solves use,
// the stop and progress hooks, and the report it fills.
struct StageContext {
  const Problem& problem;
  const std::vector<StartGuess>& candidates;
  const RefineSettings& settings;
  const StopRequest& stop;
  const RefineProgress& progress;
  TaskRunner& runner;
  WorkerPool& pool;
  RefinementReport& report;
  bool hard;            // the full grid's mode is the hard one
  bool screen;          // the starts are screened on a coarser grid first
  int count;            // candidates
  // What a task in a worker process polls: the run's stop, or its parent telling it.
  StopRequest task_stop = [this] { return stopped() || worker_told_to_stop(); };

  StageContext(const Problem& p, const std::vector<StartGuess>& c, const RefineSettings& s, const StopRequest& st,
               const RefineProgress& pr, TaskRunner& tr, WorkerPool& wp, RefinementReport& r, bool screened)
      : problem(p), candidates(c), settings(s), stop(st), progress(pr), runner(tr), pool(wp), report(r),
        hard(s.transcription.mode == ConstraintMode::kHard), screen(screened), count(static_cast<int>(c.size())) {}
  StageContext(const StageContext&) = delete;  // task_stop points at this one
  StageContext& operator=(const StageContext&) = delete;

  bool stopped() const { return stop && stop(); }
  // The starts worth screening (refine.screen_limit; 0: all), or solving on the full grid unscreened.
  int start_limit() const { return settings.screen_limit > 0 ? std::min(settings.screen_limit, count) : count; }
  // Every decision of the stage on a stop is the runner's agreement, so that every rank that runs
  // the stage alike (mpi_tasks.hpp) takes it at the same point; a task polls its own stop only.
  bool agreed_stop() const { return runner.agree_stop(stopped()); }
  void say(const std::string& message) const {
    if (progress) progress(message);
  }
};

// Every start's entry in the report before any solve, and the order in which they are tried.
std::vector<int> rank_starts(StageContext& ctx) {
  RefinementReport& report = ctx.report;
  const int count = ctx.count;
  report.starts.resize(count);
  for (int i = 0; i < count; ++i) {
    StartResult& r = report.starts[i];
    r.screen.status = r.nlp.status = NlpStatus::kNotRun;
    r.screen.route = r.nlp.route = ctx.candidates[i].route;
    r.screen.search_value = r.nlp.search_value = ctx.candidates[i].search_value;
    r.estimate = start_estimate(ctx.problem, ctx.candidates[i].trajectory);
  }
  // The most promising first: by each guess's duration and terminal miss (ties keep the
  // candidates' order).
  std::vector<int> ranked(count);
  std::iota(ranked.begin(), ranked.end(), 0);
  std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) {
    const double ea = report.starts[a].estimate, eb = report.starts[b].estimate;
    return std::isnan(eb) ? !std::isnan(ea) : ea < eb;
  });
  for (int r = 0; r < count; ++r) report.starts[ranked[r]].rank = r;
  return ranked;
}

// What the full grid starts from: the screened solution where there is one.
struct Shortlist {
  std::vector<StartGuess> from;
  std::vector<int> order;  // the full grid's order of candidates
  std::vector<std::unique_ptr<ShootingTranscription>> screened_on;  // each start's coarse grid
};

// The screening's solves: their grid, their solver settings and how many starts they take.
struct Screening {
  TranscriptionSettings coarse;
  NlpOptions nlp;  // the screening solves': a looser tolerance, fewer iterations
  int limit = 0;
  TranscriptionSettings coarse_for(const StageContext& ctx, int i) const {
    return around(coarse, ctx.candidates[i].trajectory);
  }
};

Screening screening_of(const StageContext& ctx, int screen_intervals) {
  const RefineSettings& settings = ctx.settings;
  Screening sc;
  // The soft objective ranks the basins in either mode: its solves are smooth and short, where the
  // hard mode's active sets cost several times the iterations (measured: 35 against 80 per start).
  sc.coarse = settings.transcription;
  sc.coarse.intervals = screen_intervals;
  sc.coarse.mode = ConstraintMode::kSoft;
  sc.coarse.margin = 0.0;
  sc.nlp = settings.nlp_options();
  sc.nlp.tolerance = std::max(settings.tolerance, 1e-4);  // ranks basins; the full grid converges
  if (settings.screen_iterations > 0) sc.nlp.max_iterations = std::min(settings.max_iterations, settings.screen_iterations);
  sc.limit = ctx.start_limit();
  return sc;
}

// One round of the screening: the starts of `batch` solved on the coarse grid and recorded; the
// usable ones join the full grid's order, the others `failed`.
void screen_round(StageContext& ctx, const Screening& sc, const std::vector<int>& batch, Shortlist& list,
                  std::vector<int>& failed, bool rerun = false) {
  RefinementReport& report = ctx.report;
  const auto task = [&](int t, bool forked) {
    const int i = batch[t];
    ShootingTranscription tr(ctx.problem, sc.coarse_for(ctx, i));
    tr.use_pool(forked ? nullptr : &ctx.pool);  // a child has none of the parent's threads
    const Eigen::VectorXd guess = guess_from_trajectory(tr, ctx.candidates[i].trajectory);
    couple_near(tr, guess);
    return to_bytes(solve_transcription(tr, guess, sc.nlp, ctx.task_stop));
  };
  const auto done = [&](int t, const ProcessTaskResult& res) {
    const int i = batch[t];
    std::ostringstream o;
    if (rerun) o << "solved again " << t + 1 << "/" << batch.size() << " " << ctx.candidates[i].route << ": ";
    else o << "screened " << report.screened + t + 1 << "/" << sc.limit << " " << ctx.candidates[i].route << ": ";
    if (!res.ok) {
      o << "failed (" << res.error << ")";
    } else {
      const NlpSolution s = nlp_solution_from_bytes(res.bytes);
      o << "J = " << s.J << " (" << to_string(s.status) << ", " << s.iterations << " iterations, " << seconds_text(s.seconds) << ")";
    }
    ctx.say(o.str());
  };
  const std::vector<ProcessTaskResult> results = ctx.runner.run(static_cast<int>(batch.size()), task, ctx.stop, done);
  const bool cut = ctx.agreed_stop();  // a failed task is one that was not run when the stage was stopped
  for (std::size_t t = 0; t < batch.size(); ++t) {
    const int i = batch[t];
    NlpSolution& r = report.starts[i].screen;
    const double probed = rerun ? r.seconds : 0.0;  // a rerun's start counts its probe's time too
    if (results[t].ok) {
      r = nlp_solution_from_bytes(results[t].bytes);
      r.seconds += probed;
    } else {
      r.status = cut ? NlpStatus::kNotRun : NlpStatus::kFailed;
      r.message = results[t].error;
    }
    r.route = ctx.candidates[i].route;
    r.search_value = ctx.candidates[i].search_value;
    if (r.status == NlpStatus::kNotRun) continue;
    if (!rerun) ++report.screened;
    list.screened_on[i] = std::make_unique<ShootingTranscription>(ctx.problem, sc.coarse_for(ctx, i));
    if (usable(r) && r.z.size() == list.screened_on[i]->variable_count()) {
      list.from[i].trajectory = trajectory_of(*list.screened_on[i], r.z);
      list.order.push_back(i);
    } else {
      failed.push_back(i);
    }
  }
}

// The screening: the starts in `ranked` order on the coarse grid, a round at a time, up to the
// limit; the full grid's order becomes the usable ones by screened J, then the failed ones.
// The kReruns best starts the probe left at its iteration limit, solved again from their guesses
// with the full screening budget; their results replace the probe's.
void rerun_unfinished(StageContext& ctx, const Screening& sc, Shortlist& list, std::vector<int>& failed) {
  std::vector<int> unfinished;
  for (int i = 0; i < ctx.count; ++i)
    if (ctx.report.starts[i].screen.status == NlpStatus::kIterationLimit) unfinished.push_back(i);
  const auto J = [&](int i) { return ctx.report.starts[i].screen.J; };
  std::stable_sort(unfinished.begin(), unfinished.end(), [&](int a, int b) { return J(a) < J(b); });
  if (unfinished.size() > static_cast<std::size_t>(kReruns)) unfinished.resize(kReruns);
  if (unfinished.empty()) return;
  for (const int i : unfinished) {
    std::erase(list.order, i);
    std::erase(failed, i);
  }
  screen_round(ctx, sc, unfinished, list, failed, true);
}

void screen_starts(StageContext& ctx, const std::vector<int>& ranked, int screen_intervals, Shortlist& list) {
  RefinementReport& report = ctx.report;
  const int count = ctx.count, P = ctx.runner.workers();
  const auto screen_start = std::chrono::steady_clock::now();
  const Screening sc = screening_of(ctx, screen_intervals);
  const int limit = sc.limit;
  ctx.say("screening " + std::to_string(limit) + " of " + std::to_string(count) + " starts on " +
          std::to_string(screen_intervals) + " intervals, best estimate first, in " + std::to_string(P) +
          (ctx.runner.ranks() > 1 ? " ranks" : P == 1 ? " process" : " processes"));
  std::vector<int> failed;
  report.screening_stop = limit < count ? "the limit of " + std::to_string(limit) + " starts (refine.screen_limit)"
                                        : "every start screened";
  Screening probe = sc;
  const int probe_iterations = ctx.settings.screen_probe_iterations;
  bool probing = probe_iterations > 0 && sc.nlp.max_iterations > probe_iterations;
  if (probing) probe.nlp.max_iterations = probe_iterations;
  for (int r0 = 0, end = 0; r0 < count; r0 = end) {
    if (ctx.agreed_stop()) {
      report.screening_stop = "interrupted";
      break;
    }
    if (r0 >= limit && probing) {
      probing = false;
      rerun_unfinished(ctx, sc, list, failed);
    }
    // Past the limit only while no screened start has converged: one basin at least.
    if (r0 >= limit && !list.order.empty()) break;
    // A round ends at the limit, so that a limit between two rounds' ends is kept.
    end = std::min({count, r0 + kScreenRound, r0 < limit ? limit : count});
    screen_round(ctx, probing ? probe : sc, std::vector<int>(ranked.begin() + r0, ranked.begin() + end), list, failed);
  }
  if (probing && !ctx.agreed_stop()) rerun_unfinished(ctx, sc, list, failed);
  const auto key = [&](int i) { return report.starts[i].screen.J; };
  std::stable_sort(list.order.begin(), list.order.end(), [&](int a, int b) { return key(a) < key(b); });
  list.order.insert(list.order.end(), failed.begin(), failed.end());  // from their own guesses, as a last resort
  report.screen_seconds = seconds_since(screen_start);
  ctx.say("screening done: " + std::to_string(report.screened) + " of " + std::to_string(count) + " starts (" +
          report.screening_stop + ") in " + seconds_text(report.screen_seconds));
}

// What the full-grid solves so far showed, as the lead caller saw it, and where they stand in the
// full grid's order.
struct Finalists {
  double best_screened = std::numeric_limits<double>::infinity();
  double gap = 0.0;  // RefineSettings::finalist_gap
  int feasible_count = 0;
  // A converged start that reaches the targets is a local optimum of the problem asked for, even
  // when (soft) its penalties cut a corner beyond the tolerance.
  bool any_reached = false;
  std::set<std::string> feasible_routes;  // route classes of the feasible finalists
  // Screened values of the finalists that reached the targets, feasible or not: a start that
  // screened within kMirrorTie of one of them converges to that optimum (or its mirror image)
  // again, keeping or breaking the same constraints (field_08_5 of the held-out set: rollout_2
  // screened 7e-5 from rollout_1, whose optimum cut an obstacle, and took 4.7 s to converge to the
  // same cut, 1e-5 away in J). A route class alone says less: two double integrators of one class
  // converged to J = 2.386, cutting d by 8 %, and to 2.695, keeping it (test_stage_truth.cpp).
  std::vector<double> reached_screened;
  std::size_t pos = 0;
  // Full-grid solves so far. Once one reached the targets, at most 2·finalists: when the soft
  // penalties let the best finalists cut an obstacle beyond the tolerance, the next ones in the
  // screening's order do too (field_08_1: 6 solves for 2 that kept the constraints, the winner the
  // first), and the hard fallback (hard_refinement.hpp) is the way to a trajectory that keeps them.
  int solved = 0;
  bool within_gap(const NlpSolution& sc) const { return usable(sc) && sc.J <= best_screened * (1.0 + gap); }
};

// Starts converged together, and their route classes (empty: not screened usably).
struct Batch {
  std::vector<int> starts;
  std::vector<std::string> routes;
};

// The next batch: the best screened start not yet tried, with the next ones within the gap, up to
// `want` of them.
Batch choose_batch(const StageContext& ctx, const Shortlist& list, Finalists& f, int want) {
  Batch batch;
  while (f.pos < list.order.size() && static_cast<int>(batch.starts.size()) < want) {
    const int i = list.order[f.pos];
    const NlpSolution& sc = ctx.report.starts[i].screen;
    if (ctx.screen && !batch.starts.empty() && !f.within_gap(sc)) break;
    ++f.pos;
    // Two starts that screened into one route class converge to one local optimum, and two whose
    // screened values tie to 0.1 % are, in practice, mirror images of one optimum (the paper's
    // layout is point-symmetric; the 16-robot circle's keep-left and keep-right screened 3e-4
    // apart and converged 8e-6 apart, 230 full-grid iterations each): one is enough.
    const std::string route = usable(sc) ? route_class(ctx.problem.group, list.from[i].trajectory) : std::string();
    const auto tie = [&](double v) { return std::abs(v - sc.J) <= kMirrorTie * std::abs(v); };
    if (usable(sc) && (f.feasible_routes.count(route) || std::count(batch.routes.begin(), batch.routes.end(), route)))
      continue;
    bool tied = std::any_of(f.reached_screened.begin(), f.reached_screened.end(), tie);
    for (int b : batch.starts) tied = tied || tie(ctx.report.starts[b].screen.J);
    if (usable(sc) && tied) continue;
    batch.starts.push_back(i);
    batch.routes.push_back(route);
  }
  return batch;
}

// A finalist's full-grid solve: warm from its screened solution (in hard mode first solved hard on
// the coarse grid), else cold from its own guess. Its bytes: the solution, then the hard coarse
// solve's cost.
std::string converge_task(const StageContext& ctx, const Shortlist& list, int i, bool forked) {
  const RefineSettings& settings = ctx.settings;
  WorkerPool* use = forked ? nullptr : &ctx.pool;
  const NlpSolution& screened = ctx.report.starts[i].screen;
  TranscriptionSettings ts = around(settings.transcription, list.from[i].trajectory);
  WarmStart warm;  // empty: cold, from the candidate's trajectory
  double hard_seconds = 0.0;
  int restoration_failures = 0;
  if (usable(screened)) {
    const ShootingTranscription& coarse = *list.screened_on[i];
    Eigen::VectorXd zc = screened.z;
    if (ctx.hard) zc = hard_coarse_start(ctx.problem, coarse, zc, settings.hard_options(), use, ctx.task_stop, &hard_seconds, &restoration_failures);
    warm = [&coarse, zc](const ShootingTranscription& fine) { return prolong(coarse, zc, fine); };
  }
  ByteWriter w;  // the full grid's solution, then the hard coarse solve's cost
  w.put(to_bytes(solve_nlp(ctx.problem, list.from[i], ts, warm, settings, use, ctx.task_stop)));
  w.put(hard_seconds).put(static_cast<long long>(restoration_failures));
  return w.take();
}

// Start i's entry from its full-grid solve (converge_task's bytes): replayed, and in hard mode
// tightened where the replay dips.
void record_finalist(StageContext& ctx, const Shortlist& list, int i, const std::string& bytes) {
  RefinementReport& report = ctx.report;
  ByteReader in(bytes);
  NlpSolution nlp = nlp_solution_from_bytes(in.text());
  const double hard_seconds = in.real();
  const int restoration_failures = static_cast<int>(in.integer());
  TranscriptionSettings ts = around(ctx.settings.transcription, list.from[i].trajectory);
  ts.margin = nlp.margin;
  ts.point_constraints = nlp.point_constraints;
  StartResult r = verified_start(ctx.problem, ts, std::move(nlp));
  if (ctx.hard) {
    // Check points where the replay dips, solved again warm (hard_refinement.hpp).
    r.hard_seconds = hard_seconds;
    r.restoration_failures = restoration_failures;
    r = tighten_hard(ctx.problem, list.from[i], std::move(r), ctx.settings.hard_options(), &ctx.pool, ctx.stop, ctx.progress);
  }
  r.screen = std::move(report.starts[i].screen);
  r.estimate = report.starts[i].estimate;
  r.rank = report.starts[i].rank;
  r.finalist = true;
  report.starts[i] = std::move(r);
}

// The batch's starts converged on the full grid, verified and recorded.
void converge_batch(StageContext& ctx, const Shortlist& list, const std::vector<int>& batch) {
  const auto task = [&](int t, bool forked) { return converge_task(ctx, list, batch[t], forked); };
  const auto done = [&](int t, const ProcessTaskResult& res) {
    std::ostringstream o;
    o << "converged " << ctx.candidates[batch[t]].route << " on " << ctx.settings.transcription.intervals << " intervals: ";
    if (!res.ok) {
      o << "failed (" << res.error << ")";
    } else {
      ByteReader in(res.bytes);
      const NlpSolution s = nlp_solution_from_bytes(in.text());
      o << "J = " << s.J << ", t_f = " << s.t_f << " (" << to_string(s.status) << ", " << s.iterations << " iterations, "
        << seconds_text(s.seconds) << ")";
    }
    ctx.say(o.str());
  };
  const std::vector<ProcessTaskResult> results = ctx.runner.run(static_cast<int>(batch.size()), task, ctx.stop, done);
  const bool cut = ctx.agreed_stop();
  for (std::size_t t = 0; t < batch.size(); ++t) {
    const int i = batch[t];
    if (!results[t].ok) {
      ctx.report.starts[i].nlp.status = cut ? NlpStatus::kNotRun : NlpStatus::kFailed;
      ctx.report.starts[i].nlp.message = results[t].error;
      continue;
    }
    record_finalist(ctx, list, i, results[t].bytes);
  }
}

// What comes next follows the lead caller's finalists: a replay or a hard follow-up solve may
// end otherwise on another rank (IPOPT's time limit met on one rank only).
void follow_lead(StageContext& ctx, const Batch& batch, Finalists& f) {
  ByteWriter mine;
  for (int i : batch.starts)
    mine.put(static_cast<long long>(ctx.report.starts[i].reached)).put(static_cast<long long>(ctx.report.starts[i].feasible));
  const std::string lead = ctx.runner.lead(mine.take());
  ByteReader lead_in(lead);
  for (std::size_t t = 0; t < batch.starts.size(); ++t) {
    const bool reached = lead_in.integer() != 0, feasible = lead_in.integer() != 0;
    f.any_reached = f.any_reached || reached;
    f.feasible_count += feasible;
    if (batch.routes[t].empty()) continue;  // not screened usably
    if (feasible) f.feasible_routes.insert(batch.routes[t]);
    if (reached) f.reached_screened.push_back(ctx.report.starts[batch.starts[t]].screen.J);
  }
}

// The full grid: the shortlist's starts converged batch by batch until enough are feasible.
void converge_finalists(StageContext& ctx, const Shortlist& list) {
  const RefineSettings& settings = ctx.settings;
  RefinementReport& report = ctx.report;
  const auto converge_start = std::chrono::steady_clock::now();
  Finalists f;
  f.best_screened = ctx.screen && !list.order.empty() && usable(report.starts[list.order[0]].screen)
                        ? report.starts[list.order[0]].screen.J
                        : std::numeric_limits<double>::infinity();
  f.gap = settings.finalist_gap;
  // Finalists go in batches chosen from the screening alone (so that which starts are converged
  // does not depend on how many processes converge them): the best screened start not yet tried,
  // with the next ones within the gap, up to the feasible finalists still wanted.
  // The stop is agreed on every pass, the last one too, so that every rank takes part in each
  // agreement whatever this pass would decide.
  // Unscreened (the coarse grid would need the full grid's intervals), the full-grid solves are the
  // screening, and its limit holds once one reached the targets: a 32-robot obstacle field used to
  // converge all of its 45 starts, 35–70 s each, six of them into one optimum.
  const int limit = ctx.start_limit();
  while (!ctx.agreed_stop() && f.pos < list.order.size()) {
    if (ctx.screen && f.any_reached &&
        (f.feasible_count >= settings.finalists || f.solved >= 2 * settings.finalists ||
         !f.within_gap(report.starts[list.order[f.pos]].screen)))
      break;
    if (!ctx.screen && f.any_reached && f.solved >= limit) {
      report.screening_stop = "not screened; the limit of " + std::to_string(limit) + " full-grid solves (refine.screen_limit)";
      break;
    }
    const int want = ctx.screen ? std::max(1, settings.finalists - f.feasible_count) : ctx.runner.workers();
    const Batch batch = choose_batch(ctx, list, f, want);
    if (batch.starts.empty()) break;
    f.solved += static_cast<int>(batch.starts.size());
    converge_batch(ctx, list, batch.starts);
    follow_lead(ctx, batch, f);
  }
  if (!ctx.screen && ctx.stopped()) report.screening_stop = "not screened; interrupted";
  report.converge_seconds = seconds_since(converge_start);
}

// The best feasible finalist; failing that, the best that reached the targets (its status will
// say which constraint it violates): both are better answers than the search's.
int pick_winner(const StageContext& ctx) {
  const RefinementReport& report = ctx.report;
  const auto verified_key = [&](const StartResult& r) { return ctx.hard ? r.verification.t_f : r.verification.J; };
  int winner = -1;
  for (bool need_feasible : {true, false}) {
    for (int i = 0; i < ctx.count; ++i) {
      const StartResult& s = report.starts[i];
      if (!s.finalist || !(need_feasible ? s.feasible : s.reached)) continue;
      if (winner < 0 || verified_key(s) < verified_key(report.starts[winner])) winner = i;
    }
    if (winner >= 0) break;
  }
  return winner;
}

}  // namespace

std::string seconds_text(double s) {
  std::ostringstream o;
  o.precision(s < 10 ? 2 : 3);
  o << s << " s";
  return o.str();
}

RefinementReport refine_candidates(const Problem& problem, const std::vector<StartGuess>& candidates,
                                   const RefineSettings& settings, const StopRequest& stop,
                                   const RefineProgress& progress, TaskRunner* tasks) {
  ProcessTaskRunner processes(settings.processes);
  TaskRunner& runner = tasks ? *tasks : processes;
  const auto start = std::chrono::steady_clock::now();
  const int screen_intervals = screening_intervals(problem, settings);
  const bool screen = screen_intervals < settings.transcription.intervals;
  RefinementReport report;
  report.ran = true;
  report.mode = settings.transcription.mode;
  report.intervals = settings.transcription.intervals;
  report.screen_intervals = screen ? screen_intervals : 0;
  report.processes = runner.workers() / runner.ranks();  // on each rank
  report.ranks = runner.ranks();
  WorkerPool pool(std::max(1, problem.optimizer.resolved_threads()));
  StageContext ctx(problem, candidates, settings, stop, progress, runner, pool, report, screen);
  const std::vector<int> ranked = rank_starts(ctx);
  Shortlist list{candidates, {}, std::vector<std::unique_ptr<ShootingTranscription>>(ctx.count)};
  if (screen) {
    screen_starts(ctx, ranked, screen_intervals, list);
  } else {
    list.order = ranked;
    report.screening_stop = "not screened; every start solved";
    const std::string why = settings.screen_intervals > 0 ? "refine.screen_intervals is the full grid's"
                                                          : "the obstacles' size asks for all " +
                                                                std::to_string(settings.transcription.intervals) + " intervals";
    ctx.say("no screening (" + why + "): the best " +
            std::to_string(ctx.start_limit()) +
            " of " + std::to_string(ctx.count) + " starts by estimate solved on the full grid (more while none reaches the targets)");
  }
  converge_finalists(ctx, list);
  report.winner = pick_winner(ctx);
  report.seconds = seconds_since(start);
  return report;
}

}  // namespace ocp_group
