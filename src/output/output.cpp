#include "ocp_group/output/output.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "ocp_group/version.hpp"

namespace ocp_group {

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  // POSIX calls, so a failure names its cause (a full disk says "No space left on device").
  auto fail = [&](const std::string& what, int error) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot " + what + " " + path.string() + ": " + std::strerror(error));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail("create", errno);
  if (!write_all(fd, content)) {
    const int error = errno;
    ::close(fd);
    fail("write", error);
  }
  if (::close(fd) != 0) fail("write", errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename into place", errno);
}

bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

namespace {

// yaml-cpp writes 1e-06 and 2e+20, which YAML 1.2 reads as numbers but YAML 1.1 (PyYAML's
// safe_load) reads as strings: its floats need a dot. Every plain scalar of that shape gets ".0"
// before its exponent (1.0e-06), which both read as the same number. Only tokens standing alone
// (after a space, '[', ',' or a line start, before a space, ',', ']', '}' or the line end) are touched.
std::string yaml_numbers_for_every_reader(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 64);
  const auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  const auto opens = [](char c) { return c == ' ' || c == '[' || c == ',' || c == '\n' || c == '{'; };
  const auto closes = [](char c) { return c == ' ' || c == ',' || c == ']' || c == '}' || c == '\n'; };
  std::size_t i = 0;
  while (i < text.size()) {
    if (i == 0 || opens(text[i - 1])) {
      std::size_t k = i;
      if (k < text.size() && (text[k] == '-' || text[k] == '+')) ++k;
      const std::size_t digits = k;
      while (k < text.size() && is_digit(text[k])) ++k;
      if (k > digits && k + 2 < text.size() && (text[k] == 'e' || text[k] == 'E') &&
          (text[k + 1] == '-' || text[k + 1] == '+') && is_digit(text[k + 2])) {
        std::size_t end = k + 2;
        while (end < text.size() && is_digit(text[end])) ++end;
        if (end == text.size() || closes(text[end])) {
          out.append(text, i, k - i);
          out += ".0";
          out.append(text, k, end - k);
          i = end;
          continue;
        }
      }
    }
    out += text[i++];
  }
  return out;
}

YAML::Emitter& seq(YAML::Emitter& e, const Eigen::VectorXd& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < v.size(); ++i) e << v[i];
  return e << YAML::EndSeq;
}
YAML::Emitter& pair(YAML::Emitter& e, double lo, double hi) {
  return e << YAML::Flow << YAML::BeginSeq << lo << hi << YAML::EndSeq;
}
// YAML has no infinity literal that every reader takes; write .inf the way YAML 1.2 spells it.
void number(YAML::Emitter& e, double v) {
  if (std::isinf(v)) e << (v > 0 ? ".inf" : "-.inf");
  else if (std::isnan(v)) e << ".nan";
  else e << v;
}

// The problem file's sections, in the loader's order (problem-format.md): each writes its keys.
void emit_robots(YAML::Emitter& e, const Problem& p) {
  e << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (const Robot& r : p.group.robots()) {
    e << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value << r.name;
    e << YAML::Key << "model" << YAML::Value << std::string(r.model->name());
    e << YAML::Key << "initial" << YAML::Value;
    seq(e, r.initial);
    e << YAML::Key << "target" << YAML::Value;
    seq(e, r.target);
    e << YAML::Key << "control_lower" << YAML::Value;
    seq(e, r.control_lower);
    e << YAML::Key << "control_upper" << YAML::Value;
    seq(e, r.control_upper);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

void emit_layout_and_cost(YAML::Emitter& e, const Problem& p) {
  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const CircularObstacle& o : p.group.obstacles()) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
    pair(e, o.x, o.y);
    e << YAML::Key << "radius" << YAML::Value << o.radius << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "min_distance" << YAML::Value << p.group.min_distance();
  e << YAML::Key << "epsilon" << YAML::Value << p.cost.epsilon;
  e << YAML::Key << "epsilon0" << YAML::Value << p.cost.epsilon0;
  e << YAML::Key << "weights" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "a" << YAML::Value
    << p.cost.a << YAML::Key << "b" << YAML::Value << p.cost.b << YAML::Key << "c" << YAML::Value << p.cost.c
    << YAML::EndMap;
  e << YAML::Key << "objective" << YAML::Value << to_string(p.cost.objective);
  e << YAML::Key << "constraint_tolerance" << YAML::Value << p.constraint_tolerance;
}

void emit_method_sections(YAML::Emitter& e, const Problem& p) {
  e << YAML::Key << "pmp" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "t_plus" << YAML::Value << p.pmp.t_plus;
  e << YAML::Key << "psi_bounds" << YAML::Value;
  pair(e, p.pmp.psi_lower, p.pmp.psi_upper);
  e << YAML::Key << "time_shift_bounds" << YAML::Value;
  pair(e, p.pmp.shift_lower, p.pmp.shift_upper);
  e << YAML::Key << "generations" << YAML::Value << p.pmp.generations << YAML::EndMap;
  e << YAML::Key << "direct" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "t_plus" << YAML::Value << p.direct.t_plus;
  e << YAML::Key << "dt" << YAML::Value << p.direct.dt;
  e << YAML::Key << "node_bounds" << YAML::Value;
  pair(e, p.direct.node_lower, p.direct.node_upper);
  e << YAML::Key << "time_shift_bounds" << YAML::Value;
  pair(e, p.direct.shift_lower, p.direct.shift_upper);
  e << YAML::Key << "generations" << YAML::Value << p.direct.generations << YAML::EndMap;
}

void emit_optimizer(YAML::Emitter& e, const Problem& p) {
  const SomaOptions& o = p.optimizer;
  e << YAML::Key << "optimizer" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "population" << YAML::Value << o.population;
  e << YAML::Key << "path_length" << YAML::Value << o.path_length;
  e << YAML::Key << "step" << YAML::Value << o.step;
  e << YAML::Key << "prt" << YAML::Value << o.prt;
  e << YAML::Key << "alpha" << YAML::Value << o.alpha;
  e << YAML::Key << "beta" << YAML::Value << o.beta;
  e << YAML::Key << "tournament" << YAML::Value << o.tournament;
  e << YAML::Key << "seed" << YAML::Value << o.seed;
  e << YAML::Key << "threads" << YAML::Value << o.threads;
  e << YAML::Key << "max_evaluations" << YAML::Value << o.max_evaluations;
  e << YAML::Key << "stall_generations" << YAML::Value << o.stall_generations;
  e << YAML::Key << "restart_generations" << YAML::Value << o.restart_generations;
  if (std::isfinite(o.target_value)) e << YAML::Key << "target_value" << YAML::Value << o.target_value;
  e << YAML::EndMap;
}

void emit_integrator(YAML::Emitter& e, const Problem& p) {
  const IntegratorSettings& s = p.integrator;
  e << YAML::Key << "integrator" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << to_string(s.kind);
  e << YAML::Key << "rtol" << YAML::Value << s.rtol;
  e << YAML::Key << "atol" << YAML::Value << s.atol;
  e << YAML::Key << "max_steps" << YAML::Value << s.max_steps;
  e << YAML::Key << "max_step" << YAML::Value << s.max_step;
  e << YAML::Key << "max_events" << YAML::Value << s.max_events;
  e << YAML::Key << "rk4_dt" << YAML::Value << s.rk4_dt;
  e << YAML::Key << "output_dt" << YAML::Value << s.output_dt;
  e << YAML::Key << "stop_check_dt" << YAML::Value << s.stop_check_dt;
  e << YAML::EndMap;
}

void emit_refine(YAML::Emitter& e, const Problem& p) {
  const RefineSettings& r = p.refine;
  e << YAML::Key << "refine" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << r.enabled;
  e << YAML::Key << "constraints" << YAML::Value << to_string(r.transcription.mode);
  e << YAML::Key << "intervals" << YAML::Value << r.transcription.intervals;
  e << YAML::Key << "substeps" << YAML::Value << r.transcription.substeps;
  e << YAML::Key << "margin" << YAML::Value << r.transcription.margin;
  e << YAML::Key << "starts" << YAML::Value << r.starts;
  e << YAML::Key << "geometric_starts" << YAML::Value << r.geometric_starts;
  e << YAML::Key << "rollout_starts" << YAML::Value << r.rollout_starts;
  e << YAML::Key << "search_generations" << YAML::Value << r.search_generations;
  e << YAML::Key << "screen_intervals" << YAML::Value << r.screen_intervals;
  e << YAML::Key << "screen_limit" << YAML::Value << r.screen_limit;
  e << YAML::Key << "screen_iterations" << YAML::Value << r.screen_iterations;
  e << YAML::Key << "screen_probe_iterations" << YAML::Value << r.screen_probe_iterations;
  e << YAML::Key << "finalists" << YAML::Value << r.finalists;
  e << YAML::Key << "finalist_gap" << YAML::Value << r.finalist_gap;
  e << YAML::Key << "max_iterations" << YAML::Value << r.max_iterations;
  e << YAML::Key << "tolerance" << YAML::Value << r.tolerance;
  e << YAML::Key << "acceptable_tolerance" << YAML::Value << r.acceptable_tolerance;
  e << YAML::Key << "acceptable_iterations" << YAML::Value << r.acceptable_iterations;
  e << YAML::Key << "max_seconds" << YAML::Value << r.max_seconds;
  e << YAML::Key << "margin_rounds" << YAML::Value << r.margin_rounds;
  e << YAML::Key << "mesh_rounds" << YAML::Value << r.mesh_rounds;
  e << YAML::Key << "hard_fallback" << YAML::Value << r.hard_fallback;
  e << YAML::Key << "extremal" << YAML::Value << to_string(r.extremal);
  e << YAML::Key << "extremal_epsilon" << YAML::Value << r.extremal_epsilon;
  e << YAML::Key << "extremal_intervals" << YAML::Value << r.extremal_intervals;
  e << YAML::Key << "extremal_substeps" << YAML::Value << r.extremal_substeps;
  e << YAML::EndMap;
}

void emit_island_settings(YAML::Emitter& e, const Problem& p) {
  e << YAML::Key << "islands" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "migration_interval" << YAML::Value << p.islands.migration_interval;
  e << YAML::Key << "migrants" << YAML::Value << p.islands.migrants;
  e << YAML::Key << "topology" << YAML::Value << to_string(p.islands.topology);
  e << YAML::EndMap;
}

void emit_problem(YAML::Emitter& e, const Problem& p) {
  e << YAML::BeginMap;
  emit_robots(e, p);
  emit_layout_and_cost(e, p);
  emit_method_sections(e, p);
  emit_optimizer(e, p);
  emit_integrator(e, p);
  emit_refine(e, p);
  emit_island_settings(e, p);
  e << YAML::EndMap;
}

void emit_evaluation_fields(YAML::Emitter& e, double t_f, double J, double F, double sum_delta, double p_phi,
                            double p_chi) {
  e << YAML::Key << "t_f" << YAML::Value << t_f;
  e << YAML::Key << "J" << YAML::Value << J;
  e << YAML::Key << "F" << YAML::Value << F;
  e << YAML::Key << "terminal_error" << YAML::Value << sum_delta;
  e << YAML::Key << "P_phi" << YAML::Value << p_phi;
  e << YAML::Key << "P_chi" << YAML::Value << p_chi;
}

// The hard mode's refinement keys (also a soft run's that fell back to the hard problem): the
// fallback, the hard solves' cost and the winner's final grid.
void emit_refinement_hard(YAML::Emitter& e, const RefinementReport& r) {
  if (r.hard_fallback) {
    // The default run went on from the soft winner, which broke the tolerance, to the hard problem.
    e << YAML::Key << "hard_fallback" << YAML::Value << true;
    e << YAML::Key << "soft_winner" << YAML::Value << r.soft_winner;
    if (r.fallback_weight_factor > 0.0) e << YAML::Key << "fallback_weight_factor" << YAML::Value << r.fallback_weight_factor;
  }
  // The hard stage's cost: the hard solves of every finalist (coarse, full grid, check-point rounds).
  double hard_seconds = 0.0;
  int failures = 0;
  for (const StartResult& st : r.starts) {
    hard_seconds += st.hard_seconds;
    failures += st.restoration_failures;
  }
  e << YAML::Key << "hard_seconds" << YAML::Value << hard_seconds;
  e << YAML::Key << "restoration_failures" << YAML::Value << failures;
  if (r.winner >= 0 && r.starts[r.winner].transcription.mode == ConstraintMode::kHard) {
    // The winner's grid after the mesh refinement (refine.mesh_rounds), and its rounds.
    const StartResult& w = r.starts[r.winner];
    e << YAML::Key << "final_intervals" << YAML::Value << w.transcription.intervals;
    e << YAML::Key << "mesh_rounds" << YAML::Value << w.mesh_rounds;
  }
}

// One start's entry of the refinement block: its route and rank, its screening, and as a finalist
// its full-grid solve and replay.
void emit_refinement_start(YAML::Emitter& e, const RefinementReport& r, const StartResult& st) {
  e << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "route" << YAML::Value << st.nlp.route;
  e << YAML::Key << "J_before" << YAML::Value << st.nlp.search_value;
  e << YAML::Key << "estimate" << YAML::Value;
  number(e, st.estimate);
  e << YAML::Key << "rank" << YAML::Value << st.rank;
  if (r.screen_intervals > 0) {
    e << YAML::Key << "screen_status" << YAML::Value << to_string(st.screen.status);
    e << YAML::Key << "screen_iterations" << YAML::Value << st.screen.iterations;
    e << YAML::Key << "screen_seconds" << YAML::Value << st.screen.seconds;
    e << YAML::Key << "screen_J" << YAML::Value << st.screen.J;
    e << YAML::Key << "screen_t_f" << YAML::Value << st.screen.t_f;
    e << YAML::Key << "finalist" << YAML::Value << st.finalist;
  }
  if (st.finalist) {
    e << YAML::Key << "status" << YAML::Value << to_string(st.nlp.status);
    e << YAML::Key << "iterations" << YAML::Value << st.nlp.iterations;
    e << YAML::Key << "seconds" << YAML::Value << st.nlp.seconds;
    e << YAML::Key << "J" << YAML::Value << st.nlp.J;
    e << YAML::Key << "t_f" << YAML::Value << st.nlp.t_f;
    e << YAML::Key << "verified_J" << YAML::Value << st.verification.J;
    e << YAML::Key << "verified_t_f" << YAML::Value << st.verification.t_f;
    e << YAML::Key << "verified_terminal_error" << YAML::Value << st.verification.terminal_error;
    e << YAML::Key << "min_obstacle_clearance" << YAML::Value;
    number(e, st.verification.min_obstacle_clearance);
    e << YAML::Key << "min_robot_distance" << YAML::Value;
    number(e, st.verification.min_robot_distance);
    if (st.transcription.mode == ConstraintMode::kHard) {
      e << YAML::Key << "margin" << YAML::Value << st.nlp.margin;
      e << YAML::Key << "check_points" << YAML::Value << st.check_points;
      e << YAML::Key << "hard_rounds" << YAML::Value << st.hard_rounds;
      e << YAML::Key << "intervals" << YAML::Value << st.transcription.intervals;
      e << YAML::Key << "mesh_rounds" << YAML::Value << st.mesh_rounds;
      e << YAML::Key << "mesh_seconds" << YAML::Value << st.mesh_seconds;
      e << YAML::Key << "hard_seconds" << YAML::Value << st.hard_seconds;
      e << YAML::Key << "restoration_failures" << YAML::Value << st.restoration_failures;
    }
    e << YAML::Key << "feasible" << YAML::Value << st.feasible;
  }
  e << YAML::EndMap;
}

// The refinement block: what each start did, before and after, and which one won.
void emit_refinement(YAML::Emitter& e, const Solution& s) {
  const RefinementReport& r = s.refinement;
  e << YAML::Key << "refinement" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "solver" << YAML::Value << "IPOPT, multiple shooting, exact first derivatives, finite-difference Hessian";
  e << YAML::Key << "constraints" << YAML::Value << to_string(r.mode);
  e << YAML::Key << "intervals" << YAML::Value << r.intervals;
  e << YAML::Key << "screen_intervals" << YAML::Value << r.screen_intervals;
  e << YAML::Key << "routes_seen" << YAML::Value << r.routes_seen;
  e << YAML::Key << "adopted" << YAML::Value << s.refined;
  e << YAML::Key << "winner" << YAML::Value << r.winner;
  e << YAML::Key << "search_J" << YAML::Value << s.search.best_value;
  e << YAML::Key << "refined_J" << YAML::Value << (r.winner >= 0 ? r.starts[r.winner].verification.J : s.search.best_value);
  e << YAML::Key << "seconds" << YAML::Value << r.seconds;
  e << YAML::Key << "processes" << YAML::Value << r.processes;
  e << YAML::Key << "ranks" << YAML::Value << r.ranks;
  if (r.screen_intervals > 0) {
    e << YAML::Key << "screened" << YAML::Value << r.screened;
    e << YAML::Key << "screening_stop" << YAML::Value << r.screening_stop;
    e << YAML::Key << "screen_seconds" << YAML::Value << r.screen_seconds;
  }
  e << YAML::Key << "converge_seconds" << YAML::Value << r.converge_seconds;
  if (r.mode == ConstraintMode::kHard || r.hard_fallback) emit_refinement_hard(e, r);
  e << YAML::Key << "starts" << YAML::Value << YAML::BeginSeq;
  for (const StartResult& st : r.starts) emit_refinement_start(e, r, st);
  e << YAML::EndSeq;
  e << YAML::EndMap;
}

// The island search: ranks, schedule, each island's best and work, and the cost of the migrations.
void emit_islands(YAML::Emitter& e, const IslandReport& r) {
  e << YAML::Key << "islands" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "ranks" << YAML::Value << r.islands;
  e << YAML::Key << "migration_interval" << YAML::Value << r.settings.migration_interval;
  e << YAML::Key << "migrants" << YAML::Value << r.settings.migrants;
  e << YAML::Key << "topology" << YAML::Value << to_string(r.settings.topology);
  e << YAML::Key << "migrations" << YAML::Value << r.migrations;
  e << YAML::Key << "bytes_per_migration" << YAML::Value << r.bytes_per_migration;
  e << YAML::Key << "best_island" << YAML::Value << r.best_island;
  e << YAML::Key << "best_values" << YAML::Value << YAML::Flow << r.best_values;
  e << YAML::Key << "evaluations" << YAML::Value << YAML::Flow << r.evaluations;
  e << YAML::Key << "communication_seconds" << YAML::Value << r.communication_seconds;
  e << YAML::Key << "search_seconds" << YAML::Value << r.search_seconds;
  e << YAML::EndMap;
}

// The PMP stage: the shooting residual, H_ε drift, ε, M, and the comparison with the NLP.
void emit_extremal(YAML::Emitter& e, const Solution& s) {
  const ExtremalReport& x = s.extremal;
  const IndirectShootingResult& r = x.result;
  e << YAML::Key << "extremal" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "method" << YAML::Value
    << "indirect multiple shooting of the smoothed penalty Hamiltonian, u = c + r tanh(sigma/eps), damped Newton, "
       "started from the NLP's states and multipliers";
  e << YAML::Key << "adopted" << YAML::Value << s.extremal_adopted;
  e << YAML::Key << "converged" << YAML::Value << r.converged;
  e << YAML::Key << "epsilon" << YAML::Value << x.settings.epsilon;
  e << YAML::Key << "intervals" << YAML::Value << x.settings.intervals;
  e << YAML::Key << "substeps" << YAML::Value << x.settings.substeps;
  e << YAML::Key << "newton_iterations" << YAML::Value << r.iterations;
  e << YAML::Key << "initial_residual" << YAML::Value << r.initial_residual_norm;
  e << YAML::Key << "residual" << YAML::Value << r.residual_norm;
  e << YAML::Key << "hamiltonian_drift" << YAML::Value << r.hamiltonian_drift;
  e << YAML::Key << "J" << YAML::Value << r.objective;
  e << YAML::Key << "t_f" << YAML::Value << r.final_time;
  e << YAML::Key << "verified_J" << YAML::Value << x.verification.J;
  e << YAML::Key << "nlp_J" << YAML::Value << x.nlp_J;
  e << YAML::Key << "J_difference_to_nlp" << YAML::Value << r.objective - x.nlp_J;
  e << YAML::Key << "max_state_distance_to_nlp" << YAML::Value << x.max_state_distance;
  e << YAML::Key << "singular_fraction" << YAML::Value << r.singular_fraction;
  e << YAML::Key << "nlp_sign_agreement" << YAML::Value << x.sign_agreement;
  e << YAML::Key << "nlp_bang_samples" << YAML::Value << x.bang_samples;
  e << YAML::Key << "seconds" << YAML::Value << x.seconds;
  e << YAML::Key << "message" << YAML::Value << x.message;
  e << YAML::EndMap;
}

// The worst excursion of each phase constraint on the verified samples, with who, where and when.
void emit_constraints(YAML::Emitter& e, const Group& g, const ConstraintCheck& c) {
  e << YAML::Key << "constraints" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "tolerance" << YAML::Value << c.tolerance;
  e << YAML::Key << "kept" << YAML::Value << !c.violated();
  if (c.obstacle.found)
    e << YAML::Key << "deepest_obstacle_cut" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "robot"
      << YAML::Value << g.robot(c.obstacle.robot).name << YAML::Key << "obstacle" << YAML::Value << c.obstacle.other
      << YAML::Key << "clearance" << YAML::Value << c.obstacle.value << YAML::Key << "relative" << YAML::Value
      << c.obstacle.relative << YAML::Key << "t" << YAML::Value << c.obstacle.t << YAML::Key << "violated"
      << YAML::Value << c.obstacle_violated() << YAML::EndMap;
  if (c.robots.found)
    e << YAML::Key << "closest_robots" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "robots"
      << YAML::Value << YAML::Flow << YAML::BeginSeq << g.robot(c.robots.robot).name << g.robot(c.robots.other).name
      << YAML::EndSeq << YAML::Key << "distance" << YAML::Value << c.robots.value << YAML::Key << "relative"
      << YAML::Value << c.robots.relative << YAML::Key << "t" << YAML::Value << c.robots.t << YAML::Key
      << "violated" << YAML::Value << c.robots_violated() << YAML::EndMap;
  e << YAML::EndMap;
}

}  // namespace

std::string problem_yaml(const Problem& problem) {
  YAML::Emitter e;
  e.SetDoublePrecision(15);
  emit_problem(e, problem);
  return yaml_numbers_for_every_reader(std::string(e.c_str()) + "\n");
}

TrajectoryTable trajectory_table(const Problem& problem, const Solution& s) {
  const Group& g = problem.group;
  std::map<std::string, std::string> kind_of{{"H_eps", "hamiltonian"}};
  for (const Robot& r : g.robots()) {
    for (const std::string& x : r.model->state_names()) {
      kind_of[r.name + "_" + x] = "state";
      kind_of[r.name + "_psi_" + x] = "costate";
    }
    for (const std::string& u : r.model->control_names()) {
      kind_of[r.name + "_" + u] = "control";
      kind_of[r.name + "_sigma_" + u] = "switching";
    }
  }
  TrajectoryTable table;
  auto add = [&](const std::string& name, const char* kind) {
    table.columns.push_back(name);
    table.kinds.push_back(kind);
  };
  add("t", "time");
  for (const auto& c : s.trajectory_columns) {
    const auto k = kind_of.find(c);
    add(c, k == kind_of.end() ? "other" : k->second.c_str());
  }
  for (const Robot& r : g.robots()) add(r.name + "_delta", "delta");
  for (const Robot& r : g.robots()) add(r.name + "_obstacle_clearance", "clearance");
  for (const Robot& r : g.robots()) add(r.name + "_robot_distance", "clearance");
  table.rows.reserve(s.trajectory.rows.size());
  for (const auto& row : s.trajectory.rows) {
    std::vector<double> out(row.begin(), row.end());
    const double* x = row.data() + 1;
    for (int j = 0; j < g.robot_count(); ++j) out.push_back(g.terminal_error(x, j));
    for (int j = 0; j < g.robot_count(); ++j) out.push_back(g.obstacle_clearance(x, j));
    for (int j = 0; j < g.robot_count(); ++j) out.push_back(g.nearest_robot_distance(x, j));
    table.rows.push_back(std::move(out));
  }
  return table;
}

std::string trajectory_csv(const Problem& problem, const Solution& s) {
  const TrajectoryTable table = trajectory_table(problem, s);
  std::ostringstream o;
  o << std::setprecision(12);
  for (std::size_t i = 0; i < table.columns.size(); ++i) o << (i ? "," : "") << table.columns[i];
  o << "\n";
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) o << (i ? "," : "") << row[i];
    o << "\n";
  }
  return o.str();
}

std::string log_csv(const SomaResult& search) {
  std::ostringstream o;
  o << std::setprecision(12) << "generation,evaluations,best,median,wall_seconds\n";
  for (const GenerationRecord& r : search.log)
    o << r.generation << "," << r.evaluations << "," << r.best << "," << r.median << "," << r.wall_seconds << "\n";
  return o.str();
}

// Which stage made the result, and how that stage integrated it: the search's integrator with its
// step counts, or the refinement's (indirect) multiple shooting grid, whose result no search
// integration produced.
void emit_result_integration(YAML::Emitter& e, const Problem& problem, const Solution& s) {
  const char* stage = s.extremal_adopted ? "extremal" : s.refined ? "nlp" : "search";
  e << YAML::Key << "result_stage" << YAML::Value << stage;
  if (s.extremal_adopted) {
    e << YAML::Key << "integration" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "integrator"
      << YAML::Value << "rk4 indirect multiple shooting" << YAML::Key << "arcs" << YAML::Value
      << s.extremal.settings.intervals << YAML::Key << "substeps" << YAML::Value << s.extremal.settings.substeps
      << YAML::EndMap;
  } else if (s.refined && s.refinement.winner >= 0) {
    const TranscriptionSettings& ts = s.refinement.starts[s.refinement.winner].transcription;
    e << YAML::Key << "integration" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "integrator"
      << YAML::Value << "rk4 multiple shooting" << YAML::Key << "intervals" << YAML::Value << ts.intervals
      << YAML::Key << "substeps" << YAML::Value << ts.substeps << YAML::EndMap;
  } else {
    e << YAML::Key << "integration_status" << YAML::Value << to_string(s.evaluation.status);
    e << YAML::Key << "integration" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "integrator"
      << YAML::Value << to_string(problem.integrator.kind) << YAML::Key << "steps" << YAML::Value
      << s.evaluation.stats.steps << YAML::Key << "rhs_evaluations" << YAML::Value
      << s.evaluation.stats.rhs_evaluations << YAML::Key << "events" << YAML::Value << s.evaluation.stats.events
      << YAML::EndMap;
  }
}

std::string summary_yaml(const Problem& problem, const Solution& s, const RunInfo& info) {
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  e << YAML::BeginMap;
  e << YAML::Key << "program" << YAML::Value << "ocp_group";
  e << YAML::Key << "version" << YAML::Value << kVersion;
  if (!info.command_line.empty()) e << YAML::Key << "command" << YAML::Value << info.command_line;
  e << YAML::Key << "method" << YAML::Value << to_string(s.method);
  e << YAML::Key << "mode" << YAML::Value << (s.searched ? "search" : "evaluate");
  e << YAML::Key << "status" << YAML::Value << to_string(s.status);
  e << YAML::Key << "message" << YAML::Value << s.message;
  e << YAML::Key << "interrupted" << YAML::Value << s.interrupted;
  if (s.interrupted) e << YAML::Key << "interrupted_stage" << YAML::Value << s.interrupted_stage;
  if (!s.rejected.empty()) {
    e << YAML::Key << "rejected" << YAML::Value << YAML::BeginSeq;
    for (const std::string& r : s.rejected) e << r;
    e << YAML::EndSeq;
  }
  e << YAML::Key << "signal" << YAML::Value << (info.signal.empty() ? std::string("none") : info.signal);
  emit_result_integration(e, problem, s);
  emit_evaluation_fields(e, s.evaluation.t_f, s.evaluation.J, s.evaluation.F, s.evaluation.sum_delta,
                         s.evaluation.p_phi, s.evaluation.p_chi);
  e << YAML::Key << "evaluations" << YAML::Value << (s.searched ? s.search.evaluations : 1LL);
  e << YAML::Key << "failed_evaluations" << YAML::Value << s.failed_evaluations;
  if (s.searched) {
    e << YAML::Key << "generations" << YAML::Value << (s.search.log.empty() ? 0 : s.search.log.back().generation);
    e << YAML::Key << "stop_reason" << YAML::Value << to_string(s.search.stop);
    e << YAML::Key << "restarts" << YAML::Value << s.search.restarts;
    e << YAML::Key << "search_seconds" << YAML::Value << s.search.wall_seconds;
  }
  if (s.islands.ran) emit_islands(e, s.islands);
  if (s.refinement.ran) emit_refinement(e, s);
  if (s.extremal.ran) emit_extremal(e, s);
  e << YAML::Key << "wall_seconds" << YAML::Value << s.wall_seconds;
  e << YAML::Key << "seed" << YAML::Value << info.seed;
  e << YAML::Key << "threads" << YAML::Value << info.threads;
  e << YAML::Key << "best_vector" << YAML::Value;
  seq(e, s.q);
  e << YAML::Key << "parameter_names" << YAML::Value << YAML::Flow << s.parameter_names;
  const Verification& v = s.verification;
  e << YAML::Key << "verified" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "simulated" << YAML::Value << v.simulated;
  e << YAML::Key << "method" << YAML::Value
    << "state equations under the method's controls, CVODE rtol 1e-10, dense samples every 1e-3 s";
  emit_evaluation_fields(e, v.t_f, v.J, v.F, v.terminal_error, v.p_phi, v.p_chi);
  if (std::isfinite(v.early_stop_t)) {
    // Where an early-stopping replay would have ended (Σδ < ε on the stop grid before t_f).
    e << YAML::Key << "early_stop" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "t"
      << YAML::Value << v.early_stop_t << YAML::Key << "J" << YAML::Value << v.early_stop_J << YAML::EndMap;
  }
  e << YAML::Key << "min_obstacle_clearance" << YAML::Value;
  number(e, v.min_obstacle_clearance);
  e << YAML::Key << "min_robot_distance" << YAML::Value;
  number(e, v.min_robot_distance);
  e << YAML::Key << "required_robot_distance" << YAML::Value << problem.group.min_distance();
  emit_constraints(e, problem.group, v.constraints);
  if (s.method == Method::kPmp) {
    e << YAML::Key << "hamiltonian_drift" << YAML::Value;
    number(e, v.hamiltonian_drift);
  }
  e << YAML::Key << "agrees_with_search" << YAML::Value << v.consistent();
  e << YAML::Key << "discrepancies" << YAML::Value << YAML::BeginSeq;
  for (const auto& d : v.discrepancies) e << d;
  e << YAML::EndSeq;
  e << YAML::Key << "message" << YAML::Value << v.message;
  e << YAML::EndMap;
  e << YAML::Key << "settings" << YAML::Value;
  emit_problem(e, problem);
  e << YAML::EndMap;
  return yaml_numbers_for_every_reader(std::string(e.c_str()) + "\n");
}

RunFiles render_run(const Problem& problem, const Solution& solution, const RunInfo& info) {
  RunFiles files;
  files.searched = solution.searched;
  files.trajectory = trajectory_csv(problem, solution);
  if (solution.searched) files.log = log_csv(solution.search);
  files.summary = summary_yaml(problem, solution, info);
  return files;
}

void write_run_files(const std::filesystem::path& dir, const RunFiles& files) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "trajectory.csv", files.trajectory);
  if (files.searched) write_file_atomically(dir / "log.csv", files.log);
  else std::filesystem::remove(dir / "log.csv");  // an earlier search's log does not belong to this result
  write_file_atomically(dir / "summary.yaml", files.summary);
}

void write_run(const std::filesystem::path& dir, const Problem& problem, const Solution& solution, const RunInfo& info) {
  // Every text is built first, so a failure while formatting writes nothing.
  write_run_files(dir, render_run(problem, solution, info));
}

SeriesRow series_row(const SeriesEntry& entry) {
  const Solution& s = entry.solution;
  return {entry.directory, entry.seed, to_string(s.status), s.evaluation.J, s.evaluation.t_f, s.verification.J,
          s.wall_seconds};
}

std::string series_yaml(Method method, const std::vector<SeriesEntry>& runs) {
  std::vector<SeriesRow> rows;
  for (const SeriesEntry& r : runs) rows.push_back(series_row(r));
  return series_yaml(method, rows);
}

std::string series_yaml(Method method, const std::vector<SeriesRow>& runs) {
  std::vector<double> J, tf;
  for (const auto& r : runs) {
    J.push_back(r.J);
    tf.push_back(r.t_f);
  }
  auto stats = [](YAML::Emitter& e, const char* name, std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const double median = v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
    e << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "best" << YAML::Value
      << (v.empty() ? 0.0 : v.front()) << YAML::Key << "median" << YAML::Value << median << YAML::Key << "worst"
      << YAML::Value << (v.empty() ? 0.0 : v.back()) << YAML::EndMap;
  };
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  e << YAML::BeginMap;
  e << YAML::Key << "method" << YAML::Value << to_string(method);
  e << YAML::Key << "runs" << YAML::Value << runs.size();
  stats(e, "J", J);
  stats(e, "t_f", tf);
  std::size_t best = 0;
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (J[i] < J[best]) best = i;
  if (!runs.empty()) e << YAML::Key << "best_run" << YAML::Value << runs[best].directory;
  e << YAML::Key << "seeds" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& r : runs) e << r.seed;
  e << YAML::EndSeq;
  e << YAML::Key << "run_list" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : runs) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "dir" << YAML::Value << r.directory << YAML::Key << "seed"
      << YAML::Value << r.seed << YAML::Key << "status" << YAML::Value << r.status << YAML::Key << "J"
      << YAML::Value << r.J << YAML::Key << "t_f" << YAML::Value << r.t_f << YAML::Key
      << "verified_J" << YAML::Value << r.verified_J << YAML::Key << "wall_seconds" << YAML::Value
      << r.wall_seconds << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap;
  return yaml_numbers_for_every_reader(std::string(e.c_str()) + "\n");
}

}  // namespace ocp_group
