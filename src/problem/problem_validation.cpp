// IsValid of Problem and its settings structs: the one place the rules of docs/problem-format.md
// live, so the loader, the evaluators and solve() refuse the same problems.
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "ocp_group/problem/problem.hpp"
#include "ocp_group/support/work_limits.hpp"

namespace ocp_group {

namespace {

// Collects "key rule" items separated by "; ", so the message starts with the first bad key's path.
class Complaints {
 public:
  std::ostringstream& add(const std::string& key) {
    if (!first_) out_ << "; ";
    first_ = false;
    out_ << key << " ";
    return out_;
  }
  bool finish(std::string* why) const {
    if (why) *why = out_.str();
    return first_;
  }

 private:
  std::ostringstream out_;
  bool first_ = true;
};

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }

// Robot names become CSV column names and plot labels: keep them to characters every reader takes.
bool plain_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

void check_group(const Group& g, Complaints& c) {
  if (g.robot_count() == 0) c.add("robots") << "must list at least one robot";
  std::set<std::string> names;
  for (int j = 0; j < g.robot_count(); ++j) {
    const Robot& r = g.robot(j);
    const std::string at = "robots[" + std::to_string(j) + "].";
    if (!plain_name(r.name))
      c.add(at + "name") << "must be 1 to 64 letters, digits, '_', '-' or '.' (it names CSV columns), got '" << r.name
                         << "'";
    else if (!names.insert(r.name).second)
      c.add(at + "name") << "'" << r.name << "' names two robots; names must be unique";
    if (!r.model) {
      c.add(at + "model") << "is missing";
      continue;
    }
    const int n = r.model->state_size(), m = r.model->control_size();
    if (r.initial.size() != n || !finite(r.initial)) c.add(at + "initial") << "must be " << n << " finite numbers";
    if (r.target.size() != n || !finite(r.target)) c.add(at + "target") << "must be " << n << " finite numbers";
    if (r.control_lower.size() != m || r.control_upper.size() != m || !finite(r.control_lower) ||
        !finite(r.control_upper) || !finite(r.control_upper - r.control_lower)) {
      c.add(at + "control_lower") << "and control_upper must be " << m << " finite numbers each, a finite width apart";
    } else {
      for (int i = 0; i < m; ++i)
        if (!(r.control_lower[i] < r.control_upper[i]))
          c.add(at + "control_lower") << "each lower bound must be below its upper bound; "
                                      << r.model->control_names()[i] << ": " << r.control_lower[i]
                                      << " >= " << r.control_upper[i];
    }
  }
  for (std::size_t i = 0; i < g.obstacles().size(); ++i) {
    const CircularObstacle& o = g.obstacles()[i];
    if (!std::isfinite(o.x) || !std::isfinite(o.y)) c.add("obstacles[" + std::to_string(i) + "].center") << "must be finite";
    if (!(o.radius > 0.0 && std::isfinite(o.radius)))
      c.add("obstacles[" + std::to_string(i) + "].radius") << "must be > 0 and finite, got " << o.radius;
  }
  if (!(g.min_distance() >= 0.0 && std::isfinite(g.min_distance())))
    c.add("min_distance") << "must be >= 0 and finite, got " << g.min_distance();
}

// Start and end states must keep the phase constraints (the loader says it with line numbers first).
void check_ends(const Group& g, Complaints& c) {
  const int M = g.robot_count();
  for (const char* key : {"initial", "target"}) {
    const Eigen::VectorXd x = std::string(key) == "initial" ? g.initial_state() : g.target_state();
    for (int j = 0; j < M; ++j) {
      const double clearance = g.obstacle_clearance(x.data(), j);
      if (clearance < 0.0)
        c.add("robots[" + std::to_string(j) + "]." + key)
            << "robot '" << g.robot(j).name << "' " << (std::string(key) == "initial" ? "starts" : "ends")
            << " inside an obstacle (" << -clearance << " deep)";
      if (M > 1 && g.nearest_robot_distance(x.data(), j) < g.min_distance())
        c.add("robots[" + std::to_string(j) + "]." + key)
            << "robot '" << g.robot(j).name << "' " << (std::string(key) == "initial" ? "starts" : "ends") << " "
            << g.nearest_robot_distance(x.data(), j) << " from another robot, closer than min_distance "
            << g.min_distance();
    }
  }
}

// Hard mode: the clearance asked for beyond the radii and d must hold at both ends, or no path keeps it
// (the solve would end target_missed a minute later without a word about the margin).
void check_margin(const Problem& p, Complaints& c) {
  const Group& g = p.group;
  const double margin = p.refine.transcription.margin;
  if (!p.refine.enabled || p.refine.transcription.mode != ConstraintMode::kHard || !(margin > 0.0)) return;
  const int M = g.robot_count();
  bool obstacle_said = false, robots_said = false;  // the first of each kind is enough
  for (const char* key : {"initial", "target"}) {
    const bool start = std::string(key) == "initial";
    const Eigen::VectorXd x = start ? g.initial_state() : g.target_state();
    for (int j = 0; j < M; ++j) {
      if (!g.obstacles().empty() && !obstacle_said)
        if (const double clearance = g.obstacle_clearance(x.data(), j); clearance < margin && (obstacle_said = true))
          c.add("refine.margin") << margin << " cannot be kept: robot '" << g.robot(j).name << "' "
                                 << (start ? "starts" : "ends") << " " << clearance
                                 << " from an obstacle's edge, within radius + margin";
      if (M > 1 && !robots_said)
        if (const double d = g.nearest_robot_distance(x.data(), j); d < g.min_distance() + margin && (robots_said = true))
          c.add("refine.margin") << margin << " cannot be kept: robot '" << g.robot(j).name << "' "
                                 << (start ? "starts" : "ends") << " " << d
                                 << " from another robot, closer than min_distance + margin = "
                                 << g.min_distance() + margin;
    }
  }
}

// The work of the refinement's NLP and of the extremal stage, from the settings' product.
void check_refinement_work(const Problem& p, Complaints& c) {
  if (!p.refine.enabled) return;
  const Group& g = p.group;
  const double N = p.refine.transcription.intervals, n = g.state_size(), m = g.control_size();
  const double P = n + m + 1;  // an interval's local variables [X_k, U_k, t_f]
  double variables = (N + 1) * n + N * m + 1, rows = N * n + n;
  double jacobian = n, per_point_rows = 0.0, per_point_entries = 0.0;
  for (const Robot& r : g.robots()) {
    if (!r.model) return;
    const double nj = r.model->state_size(), mj = r.model->control_size();
    jacobian += N * nj * (nj + mj + 2);
    per_point_rows += static_cast<double>(g.obstacles().size());
    per_point_entries += static_cast<double>(g.obstacles().size()) * (nj + mj + 1);
  }
  for (const auto& [j, k] : g.pairs()) {
    per_point_rows += 1;
    per_point_entries += g.robot(j).model->state_size() + g.robot(j).model->control_size() +
                         g.robot(k).model->state_size() + g.robot(k).model->control_size() + 1;
  }
  if (p.refine.transcription.mode == ConstraintMode::kHard) {
    rows += (2 * N - 1) * per_point_rows;  // every node and interval midpoint
    jacobian += (2 * N - 1) * per_point_entries;
  }
  const double hessian = N * P * (P + 1) / 2;
  if (!(variables + rows <= limits::kMaxNlpDimension))
    c.add("refine.intervals") << N << " give the refinement's NLP " << variables << " variables and " << rows
                              << " constraint rows (" << to_string(p.refine.transcription.mode)
                              << " constraints with " << g.robot_count() << " robots and " << g.obstacles().size()
                              << " obstacles; limit " << limits::kMaxNlpDimension
                              << " together): use fewer intervals, --constraints soft, or --refine none";
  else if (!(jacobian + hessian <= limits::kMaxNlpNonzeros))
    c.add("refine.intervals") << N << " give the refinement's NLP " << jacobian + hessian
                              << " Jacobian and Hessian nonzeros (limit " << limits::kMaxNlpNonzeros
                              << "): use fewer intervals or robots, or --refine none";
  if (p.refine.extremal != ExtremalUse::kNever && p.refine.transcription.mode == ConstraintMode::kSoft) {
    const double samples = static_cast<double>(p.refine.extremal_intervals) * p.refine.extremal_substeps;
    const double numbers = samples * (2 * n + 2 * m + 2);
    if (!(samples <= limits::kMaxExtremalSamples))
      c.add("refine.extremal_substeps") << "times refine.extremal_intervals is " << samples
                                        << " extremal samples, each a trajectory row (limit "
                                        << limits::kMaxExtremalSamples << ")";
    else if (!(numbers <= limits::kMaxExtremalNumbers))
      c.add("refine.extremal_substeps") << "times refine.extremal_intervals gives " << numbers
                                        << " numbers of extremal samples for " << g.robot_count() << " robots (limit "
                                        << limits::kMaxExtremalNumbers << "): fewer, or refine.extremal: never";
  }
}

void check_horizon(double t_plus, double shift_lower, double shift_upper, Complaints& c) {
  if (!(t_plus > 0.0 && std::isfinite(t_plus))) c.add("t_plus") << "must be > 0 and finite, got " << t_plus;
  if (!(shift_lower <= shift_upper && std::isfinite(shift_lower) && std::isfinite(shift_upper)))
    c.add("time_shift_bounds") << "must be finite with lower <= upper, got [" << shift_lower << ", " << shift_upper << "]";
  else if (!(t_plus + shift_lower > 0.0))
    c.add("time_shift_bounds") << "t_plus + lower shift must be > 0 so every simulation has a positive length";
  else if (!(t_plus + shift_upper <= limits::kMaxHorizon))
    c.add("time_shift_bounds") << "t_plus + upper shift (" << t_plus + shift_upper << " s) is the longest simulation (limit "
                               << limits::kMaxHorizon << " s)";
}

// The integrator's work over a simulation of length `horizon` (the caller names the method).
void check_integrator_work(const IntegratorSettings& s, double horizon, const char* method, Complaints& c) {
  const double kMax = limits::kMaxSamplesPerEvaluation;
  auto over = [&](double count) { return !(count <= kMax); };
  if (s.kind == IntegratorKind::kRk4) {
    const double step = s.stop_check_dt > 0.0 ? std::min(s.rk4_dt, s.stop_check_dt) : s.rk4_dt;
    if (over(horizon / step))
      c.add(s.stop_check_dt > 0.0 && s.stop_check_dt < s.rk4_dt ? "integrator.stop_check_dt" : "integrator.rk4_dt")
          << "gives " << horizon / step << " RK4 steps over the " << method << " horizon of " << horizon
          << " s (limit " << kMax << " per evaluation)";
  } else {
    if (s.stop_check_dt > 0.0 && over(horizon / s.stop_check_dt))
      c.add("integrator.stop_check_dt") << "gives " << horizon / s.stop_check_dt << " stop checks over the " << method
                                        << " horizon of " << horizon << " s (limit " << kMax << " per evaluation)";
    if (over(horizon / s.output_dt))
      c.add("integrator.output_dt") << "gives " << horizon / s.output_dt << " trajectory rows over the " << method
                                    << " horizon of " << horizon << " s (limit " << kMax << ")";
  }
}

}  // namespace

bool CostSettings::IsValid(std::string* why) const {
  Complaints bad;
  if (!(epsilon > 0.0 && std::isfinite(epsilon))) bad.add("epsilon") << "must be > 0, got " << epsilon;
  if (!(epsilon0 > 0.0 && std::isfinite(epsilon0))) bad.add("epsilon0") << "must be > 0, got " << epsilon0;
  for (const auto& [key, w] : {std::pair{"weights.a", a}, std::pair{"weights.b", b}, std::pair{"weights.c", c}})
    if (!(w >= 0.0 && std::isfinite(w))) bad.add(key) << "must be >= 0 and finite, got " << w;
  return bad.finish(why);
}

bool PmpSettings::IsValid(std::string* why) const {
  Complaints bad;
  check_horizon(t_plus, shift_lower, shift_upper, bad);
  if (!(psi_lower < psi_upper && std::isfinite(psi_upper - psi_lower)))
    bad.add("psi_bounds") << "must be finite with lower < upper and a finite width, got [" << psi_lower << ", " << psi_upper << "]";
  if (generations < 0) bad.add("generations") << "must be >= 0, got " << generations;
  return bad.finish(why);
}

int DirectSettings::node_count() const {
  const double k = std::floor(t_plus / dt + 1e-9) + 1.0;
  return k >= 1.0 && k <= limits::kMaxDirectNodes ? static_cast<int>(k) : 0;
}

bool DirectSettings::IsValid(std::string* why) const {
  Complaints bad;
  check_horizon(t_plus, shift_lower, shift_upper, bad);
  if (!(dt > 0.0 && std::isfinite(dt))) {
    bad.add("dt") << "must be > 0, got " << dt;
  } else if (!(t_plus > 0.0 && std::isfinite(t_plus))) {
    // said by check_horizon
  } else if (dt > t_plus) {
    bad.add("dt") << "must not exceed t_plus";
  } else if (const double k = std::floor(t_plus / dt + 1e-9) + 1.0; !(k <= limits::kMaxDirectNodes)) {
    bad.add("dt") << "gives " << k << " nodes per control, t_plus / dt + 1 (limit " << limits::kMaxDirectNodes << ")";
  }
  if (!(node_lower < node_upper && std::isfinite(node_upper - node_lower)))
    bad.add("node_bounds") << "must be finite with lower < upper and a finite width, got [" << node_lower << ", " << node_upper << "]";
  if (generations < 0) bad.add("generations") << "must be >= 0, got " << generations;
  return bad.finish(why);
}

bool Problem::IsValid(std::string* why) const {
  std::string part;
  auto section = [&](bool ok, const std::string& prefix) {
    if (ok) return true;
    // Every item of the part gets the key path of its section.
    std::string full = prefix;
    for (std::size_t at = 0, next; at <= part.size(); at = next + 2) {
      next = part.find("; ", at);
      if (next == std::string::npos) next = part.size();
      full += (at ? "; " + prefix : "") + part.substr(at, next - at);
    }
    if (why) *why = full;
    return false;
  };
  Complaints group;
  check_group(this->group, group);
  if (!section(group.finish(&part), "")) return false;
  Complaints ends;
  check_ends(this->group, ends);
  if (!section(ends.finish(&part), "")) return false;
  if (!section(cost.IsValid(&part), "")) return false;
  if (!section(pmp.IsValid(&part), "pmp.")) return false;
  if (!section(direct.IsValid(&part), "direct.")) return false;
  if (!section(optimizer.IsValid(&part), "optimizer.")) return false;
  if (!section(integrator.IsValid(&part), "integrator.")) return false;
  if (!section(refine.IsValid(&part), "refine.")) return false;
  if (!section(islands.IsValid(&part), "islands.")) return false;
  Complaints work;
  const double m = this->group.control_size(), n = this->group.state_size();
  for (const auto& [method, dimension] :
       {std::pair{"pmp", n + 1 + m}, std::pair{"direct", m * (std::floor(direct.t_plus / direct.dt + 1e-9) + 1) + 1}})
    if (const double numbers = optimizer.population * dimension; !(numbers <= limits::kMaxPopulationNumbers))
      work.add("optimizer.population") << "times the " << method << " search dimension " << dimension << " is "
                                       << numbers << " numbers to hold (limit " << limits::kMaxPopulationNumbers << ")";
  check_integrator_work(integrator, pmp.horizon(), "pmp", work);
  check_integrator_work(integrator, direct.horizon(), "direct", work);
  if (islands.migrants >= optimizer.population)
    work.add("islands.migrants") << "must be below optimizer.population (" << optimizer.population
                                 << ") so that every island keeps its best, got " << islands.migrants;
  check_margin(*this, work);
  check_refinement_work(*this, work);
  if (!(constraint_tolerance >= 0.0 && constraint_tolerance < 1.0))
    work.add("constraint_tolerance") << "must be in [0, 1), got " << constraint_tolerance;
  return section(work.finish(&part), "");
}

}  // namespace ocp_group
