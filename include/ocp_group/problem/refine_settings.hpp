#pragma once
// Settings of the refinement stage (refinement.hpp) and of its transcription
// (shooting_transcription.hpp), kept apart so that Problem can hold them.
#include <compare>
#include <functional>
#include <string>
#include <vector>

#include "ocp_group/support/enum_names.hpp"

namespace ocp_group {

// Polled while the refinement runs (every IPOPT iteration): true ends it early. Empty: never.
using StopRequest = std::function<bool()>;

enum class ConstraintMode { kSoft, kHard };
template <>
struct EnumNames<ConstraintMode> {
  static constexpr std::array<std::pair<ConstraintMode, const char*>, 2> table{
      {{ConstraintMode::kSoft, "soft"}, {ConstraintMode::kHard, "hard"}}};
};
inline const char* to_string(ConstraintMode mode) { return enum_name(mode); }

// Hard mode: one constraint checked at one more point of one interval, beyond the nodes and
// midpoints (which check every constraint): the interval, the fraction θ ∈ (0, 1) of it, and the
// constraint, numbered as a point's rows are (robot j's obstacle o at j·O + o, then the pairs).
struct CheckPoint {
  int interval = 0;
  double fraction = 0.5;
  int constraint = 0;
  auto operator<=>(const CheckPoint&) const = default;
};

struct TranscriptionSettings {
  int intervals = 80;        // N
  int substeps = 2;          // RK4 steps per interval (even: the midpoint is a substep boundary)
  ConstraintMode mode = ConstraintMode::kSoft;
  double margin = 0.0;       // hard mode: required clearance beyond r_i and d
  double t_f_lower = 1e-3;   // bounds of the final time
  double t_f_upper = 1e3;
  // Hard mode: extra check points, sorted, where the continuous trajectory dips between the nodes
  // and midpoints (hard_refinement.hpp adds them); empty by default.
  std::vector<CheckPoint> check_points;
  // The intervals' shares w_k of [0, t_f] (interval k lasts t_f·w_k, its RK4 steps t_f·w_k/substeps):
  // empty for the uniform grid (w_k = 1/N); else N positive shares summing to 1 (to 1e-9). The hard
  // mode's mesh refinement (hard_refinement.hpp) splits intervals where they need it.
  std::vector<double> interval_fractions;
  // Hard mode: the constraints checked at each node and midpoint (a working set), per point in the
  // rows' order (nodes 1 … N−1, then midpoints 0 … N−1: 2N − 1 lists), each a strictly increasing
  // list of constraint indices (robot j's obstacle o at j·O + o, then the pairs); empty: every
  // constraint at every point. The hard stages keep the ones that can come near contact
  // (hard_refinement.cpp, working_set).
  std::vector<std::vector<int>> point_constraints;

  bool IsValid(std::string* why) const;
};

// When the refined result is converged further into a PMP extremal (extremal_stage.hpp).
enum class ExtremalUse { kAuto, kAlways, kNever };  // auto: for --method pmp
template <>
struct EnumNames<ExtremalUse> {
  static constexpr std::array<std::pair<ExtremalUse, const char*>, 3> table{
      {{ExtremalUse::kAuto, "auto"}, {ExtremalUse::kAlways, "always"}, {ExtremalUse::kNever, "never"}}};
};
inline const char* to_string(ExtremalUse use) { return enum_name(use); }

// The indirect stage's defaults, owned here for the problem file and the library's
// IndirectShootingSettings alike: smoothing ε of the control law, shooting arcs, and RK4 steps per
// arc (the penalties' kinks cost RK4 its order, and 200 keep H_ε's drift below 1e-6 on the paper's
// problem; 50 give 3e-5).
inline constexpr double kExtremalEpsilon = 1e-3;
inline constexpr int kExtremalIntervals = 40;
inline constexpr int kExtremalSubsteps = 200;

// What one IPOPT solve of the refinement may spend and must reach: the NLP solver's own options
// (refinement/nlp_solver.hpp), taken from RefineSettings, which owns them (nlp_options()).
struct NlpOptions {
  int max_iterations = 3000;
  double tolerance = 1e-7;
  double acceptable_tolerance = 1e-5;
  int acceptable_iterations = 3;
  double max_seconds = 60.0;
};

// What the hard stages (refinement/hard_refinement.hpp) read: their own options, taken from
// RefineSettings, which owns them (hard_options()); the field comments there say what each does.
struct HardOptions {
  NlpOptions nlp;
  double margin = 0.0;    // the required clearance beyond r_i and d (TranscriptionSettings::margin)
  int margin_rounds = 3;
  int mesh_rounds = 1;
};

struct RefineSettings {
  bool enabled = true;          // false: the paper's pure search (--refine none)
  int starts = 8;               // distinct routes of the search refined, best first
  // The search only has to find the basins, so with refinement it runs at most this many
  // generations (0: the method's own generations, as --refine none always does). A problem file
  // that does not set it gets default_search_generations(robots).
  int search_generations = 48;
  bool geometric_starts = true; // also refine the straight-line "keep left" and "keep right" starts
  // With the geometric starts: this many collision-aware rollout starts (rollout_starts.hpp), the
  // best of distinct route classes of a short search over priority orders and passing sides.
  int rollout_starts = 3;
  TranscriptionSettings transcription;
  // Screening: every start is first solved on a grid of screen_intervals (0: automatic, see
  // screening_intervals() in route_refinement.hpp; equal to intervals: no screening), then the
  // `finalists` best whose screened value is within finalist_gap (relative) of the best are
  // solved on the full grid.
  int screen_intervals = 0;
  // Screen at most this many starts, best estimate first (0: all). A problem file that does not
  // set it gets default_screen_limit(robots).
  int screen_limit = 8;
  // IPOPT iterations of one screening solve (0: max_iterations). A screened solution only ranks its
  // basin; one stopped here with its defects closed to 1e-3 still ranks by its J. On the benchmark
  // set no start that took more than 134 screening iterations ever won (docs/performance.md), and
  // the ones that did not stop took up to 1039 (IPOPT's time limit at 16 robots).
  int screen_iterations = 150;
  // The screening first probes every start with this many IPOPT iterations and solves again, with
  // screen_iterations, the two best (by J) the probe left unfinished (0: no probe; no probe either
  // when it is not below screen_iterations). A problem file that does not set it gets
  // default_screen_probe_iterations(robots); 0 here is its value below 8 robots. At 8–16 robots the same J on every layout of the
  // benchmark and held-out sets, 1–5 s sooner where starts take 60–150 iterations, up to 1.5 s
  // later where every start finishes in 20–70 (docs/performance.md, "The screening's probe").
  int screen_probe_iterations = 0;
  // 1: in 37 runs on 16 layouts of 2-32 robots with 2 finalists, the winner was the best-screened
  // finalist every time (docs/performance.md); the second cost a full-grid solve (16 robots: 56 s).
  int finalists = 1;
  double finalist_gap = 0.02;
  // The NLP solver's options; their defaults are NlpOptions' (one owner).
  int max_iterations = NlpOptions{}.max_iterations;  // IPOPT iterations per start
  double tolerance = NlpOptions{}.tolerance;         // IPOPT's tol (scaled KKT error)
  // IPOPT may stop earlier at a point whose KKT error stays below acceptable_tolerance for
  // acceptable_iterations iterations in a row (with defects below 1e-6; IPOPT's optimal point allows
  // 1e-4). At eight robots the full-grid solve has J to 7 digits after ~70 iterations and then crept
  // for 70 more with the regularisation on (measured); the paper's problem reaches `tolerance` first.
  // 0 iterations: only `tolerance` stops.
  double acceptable_tolerance = NlpOptions{}.acceptable_tolerance;
  int acceptable_iterations = NlpOptions{}.acceptable_iterations;
  double max_seconds = NlpOptions{}.max_seconds;  // IPOPT's CPU budget per start
  // Hard mode: when the verified clearance is negative, the margin grows by the violation (plus the
  // current margin) and the start is solved again, at most this many times.
  int margin_rounds = 3;
  // Hard mode: after the verified full-grid solve, at most this many mesh-refinement rounds, each
  // splitting the intervals where a constraint is active or the control switches into quarters and
  // solving the split grid again hot, until t_f moves less than 1e-4 (relative); 0: the uniform
  // grid alone (and check points where its replay dips, as before). A file that does not set it
  // gets default_mesh_rounds(robots).
  int mesh_rounds = 1;
  // Soft mode: when the soft winner breaks the constraint tolerance, go on to the hard problem from
  // it and adopt that if it keeps the constraints (hard_refinement.hpp). An explicit
  // `--constraints soft` (or `constraints: soft` in the file) turns it off: the paper's soft J alone.
  bool hard_fallback = true;
  // The indirect stage (soft constraints only): smoothing ε of the control law, shooting arcs M.
  ExtremalUse extremal = ExtremalUse::kAuto;
  double extremal_epsilon = kExtremalEpsilon;
  int extremal_intervals = kExtremalIntervals;
  int extremal_substeps = kExtremalSubsteps;

  // Worker processes for the NLP solves (IPOPT's MUMPS is not thread-safe, so the starts use more
  // than one core only as processes). 1: every solve in this process. A run-time choice, not a
  // problem-file key: the library never forks unless its caller asks; the command asks for one
  // process per thread (--processes).
  int processes = 1;

  bool IsValid(std::string* why) const;
  NlpOptions nlp_options() const {
    return {max_iterations, tolerance, acceptable_tolerance, acceptable_iterations, max_seconds};
  }
  HardOptions hard_options() const { return {nlp_options(), transcription.margin, margin_rounds, mesh_rounds}; }
};

// The search's generations before the refinement when the problem file does not say: 48, or 4 for
// 8 robots or more. From 8 robots on, no start of the trajectory search won in 18 runs on 9 layouts
// and none was even screened (they rank behind the geometric and rollout starts; docs/performance.md):
// 4 generations gave every 8- and 16-robot layout of the benchmark set the same J to the last digit
// as 16, the search's 0.6–3.0 s down to 0.2–1.4 s.
inline int default_search_generations(int robots) { return robots >= 8 ? 4 : 48; }

// Below this many robots the keep-left/right starts also come at a brisk and a slow pace (solve.cpp).
inline constexpr int kPacedGroup = 8;

// The starts screened when the problem file does not say: 12 below 8 robots (8, and the 4 starts
// of the two paces); 6 from 8 on, where no winner of the benchmark set ranked below 5th by its
// estimate (docs/performance.md); 4 from 16 on, where one screening solve costs 10-40 s and the
// winners ranked in the first 2.
inline int default_screen_limit(int robots) { return robots >= 16 ? 4 : robots >= kPacedGroup ? 6 : 12; }

// The screening's probe when the problem file does not say: 40 iterations from 8 to 31 robots,
// none below 8 or from 32 on. At 8–16 robots every layout of the benchmark and held-out sets kept
// its J with it. At 32 every screening start is still descending at 40 iterations, the probe ranked
// two of the four by where it left them, and field_32_2 ended at J 6.13321 against 5.99022, its
// run and field_32_1's 2 and 1.8 times as long. On the ten irregular 4-robot fields two winners
// changed for worse ones (t_f 2.04098 against 2.02521, 1.91624 against 1.89439), where a whole
// screening costs a few seconds (docs/performance.md, "The screening's probe").
inline int default_screen_probe_iterations(int robots) { return robots >= kPacedGroup && robots < 32 ? 40 : 0; }

// The hard mode's mesh-refinement rounds when the problem file does not say: 1 below 8 robots, 0
// from 8 on. At eight robots (the eight-robot circle) the split grid of 227 intervals stopped at
// IPOPT's 60 s limit after 145 iterations of 0.38 s without reaching the targets; on the uniform
// grid with check points where the replay dips the run ends in 36 s at t_f = 2.25851, 0.8 % above
// the soft optimum's 2.2403 (docs/performance.md). Below 8 robots a round costs 1-3 s and wins the
// last 0.1-0.5 % (the paper's problem: t_f 1.78179 without, 1.77942 with).
inline int default_mesh_rounds(int robots) { return robots >= 8 ? 0 : 1; }

}  // namespace ocp_group
