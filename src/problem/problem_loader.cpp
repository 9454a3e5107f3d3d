#include "ocp_group/problem/problem_loader.hpp"

#include "ocp_group/problem/time_scale.hpp"

#include <optional>
#include <sys/stat.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "ocp_group/models/model_registry.hpp"
#include "ocp_group/support/work_limits.hpp"

namespace {
// Numbers in messages as a person writes them (2.5, not 2.500000).
std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

namespace ocp_group {

ProblemError::ProblemError(const std::string& source, int line, const std::string& key_path, const std::string& what)
    : std::runtime_error(source + ":" + std::to_string(line) + ": " + (key_path.empty() ? "(top level)" : key_path) +
                         ": " + what),
      key_path_(key_path),
      line_(line) {}

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// A YAML node with the path that led to it, so every message can say where it is.
class Entry {
 public:
  Entry(const YAML::Node& node, std::string path, const std::string* source, int line)
      : node_(node), path_(std::move(path)), source_(source), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const { throw ProblemError(*source_, line_, path_, what); }
  const std::string& path() const { return path_; }
  bool defined() const { return node_.IsDefined(); }

  // A mapping whose keys must all be in `allowed`.
  void expect_map(std::initializer_list<const char*> allowed) const {
    if (!node_.IsMap()) fail("must be a mapping with keys " + join({allowed.begin(), allowed.end()}));
    std::set<std::string> ok(allowed.begin(), allowed.end());
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!ok.count(key)) {
        const int line = kv.first.Mark().line + 1;
        throw ProblemError(*source_, line, child_path(key),
                           "unknown key; allowed here: " + join({allowed.begin(), allowed.end()}));
      }
    }
  }
  // A child of a mapping; messages about it point at its key's line (an absent key: this node's).
  Entry operator[](const char* key) const {
    int line = line_;
    if (node_.IsMap())
      for (const auto& kv : node_)
        if (kv.first.Scalar() == key) line = kv.first.Mark().line + 1;
    return Entry(node_[key], child_path(key), source_, line);
  }
  Entry required(const char* key) const {
    Entry e = (*this)[key];
    if (!e.defined()) e.fail(std::string("missing required key '") + key + "' in " + (path_.empty() ? "the file" : path_));
    if (e.node_.IsNull()) e.fail("missing value");
    return e;
  }

  bool is_sequence() const { return node_.IsSequence(); }
  std::size_t sequence_size() const {
    if (!node_.IsSequence()) fail("must be a list");
    return node_.size();
  }
  Entry at(std::size_t i) const {
    const YAML::Node item = node_[i];
    const int line = item.Mark().line >= 0 ? item.Mark().line + 1 : line_;
    return Entry(item, path_ + "[" + std::to_string(i) + "]", source_, line);
  }

  double number() const {
    if (!node_.IsScalar()) fail("must be a number");
    double v;
    try {
      v = node_.as<double>();
    } catch (const YAML::Exception&) {
      fail("must be a number, got '" + node_.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail("must be a finite number");
    return v;
  }
  // An integer in [lo, hi]: a value that does not fit is refused, never cut to size.
  long long integer(long long lo = std::numeric_limits<long long>::min(),
                    long long hi = std::numeric_limits<long long>::max()) const {
    if (!node_.IsScalar()) fail("must be an integer");
    long long v = 0;
    try {
      v = node_.as<long long>();
    } catch (const YAML::Exception&) {
      const bool digits = !node_.Scalar().empty() &&
                          node_.Scalar().find_first_not_of("+-0123456789") == std::string::npos;
      fail(digits ? "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                        node_.Scalar()
                  : "must be an integer, got '" + node_.Scalar() + "'");
    }
    if (v < lo || v > hi)
      fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + node_.Scalar());
    return v;
  }
  std::string text() const {
    if (!node_.IsScalar()) fail("must be a string");
    return node_.Scalar();
  }
  Eigen::VectorXd vector(int expected_size, const std::string& what_size) const {
    const std::size_t n = sequence_size();
    if (expected_size >= 0 && static_cast<int>(n) != expected_size)
      fail("must have " + std::to_string(expected_size) + " numbers (" + what_size + "), got " + std::to_string(n));
    Eigen::VectorXd v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = at(i).number();
    return v;
  }

  // Optional scalar settings: keep the default when the key is absent.
  void optional(const char* key, double& out) const {
    if ((*this)[key].defined()) out = required(key).number();
  }
  void optional(const char* key, int& out) const {
    if ((*this)[key].defined())
      out = static_cast<int>(required(key).integer(std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
  }
  void optional(const char* key, long& out) const {
    if ((*this)[key].defined())
      out = static_cast<long>(required(key).integer(std::numeric_limits<long>::min(), std::numeric_limits<long>::max()));
  }
  void optional(const char* key, long long& out) const {
    if ((*this)[key].defined()) out = required(key).integer();
  }
  void optional_bounds(const char* key, double& lo, double& hi, bool strict) const {
    if (!(*this)[key].defined()) return;
    const Entry e = required(key);
    const Eigen::VectorXd b = e.vector(2, "[lower, upper]");
    if (strict ? !(b[0] < b[1]) : !(b[0] <= b[1]))
      e.fail(std::string("lower bound must be ") + (strict ? "below" : "at most") + " the upper bound, got [" +
             num(b[0]) + ", " + num(b[1]) + "]");
    lo = b[0];
    hi = b[1];
  }
  void positive(double v, const char* key, bool allow_zero = false) const {
    if (allow_zero ? v < 0.0 : v <= 0.0)
      (*this)[key].fail(std::string("must be ") + (allow_zero ? ">= 0" : "> 0") + ", got " + num(v));
  }

 private:
  std::string child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  YAML::Node node_;
  std::string path_;
  const std::string* source_;
  int line_;
};

// The entry a key path such as "robots[1].name" or "direct.dt" names, as deep as the file has it.
Entry locate(const Entry& top, const std::string& path) {
  Entry at = top;
  std::size_t begin = 0;
  while (begin < path.size()) {
    std::size_t end = path.find_first_of(".[", begin);
    if (end == std::string::npos) end = path.size();
    if (end > begin) {
      const Entry next = at[path.substr(begin, end - begin).c_str()];
      if (!next.defined()) return at;
      at = next;
    }
    if (end < path.size() && path[end] == '[') {
      const std::size_t close = path.find(']', end);
      const std::size_t i = std::stoul(path.substr(end + 1, close - end - 1));
      if (!at.is_sequence() || i >= at.sequence_size()) return at;
      at = at.at(i);
      end = close + 1;
    }
    begin = end + 1;
  }
  return at;
}

// What the loader has not said with its own words is said by Problem::IsValid, whose message starts
// with the key path; it is reported at that key's line.
void fail_if_problem_invalid(const Entry& top, const Problem& p) {
  std::string why;
  if (p.IsValid(&why)) return;
  const std::string path = why.substr(0, why.find(' '));
  const Entry at = locate(top, path);
  if (at.path() == path) at.fail(why.substr(path.size() + 1));
  at.fail(why);
}

// An enum's value by its one name (support/enum_names.hpp); `what` names it in the message.
template <class E>
E read_enum(const Entry& entry, const char* what) {
  const std::string v = entry.text();
  if (const std::optional<E> e = enum_from_name<E>(v)) return *e;
  entry.fail("unknown " + std::string(what) + " '" + v + "'; allowed: " + enum_allowed<E>());
}

// Settings structs check themselves; their messages start with the field name, which is the key.
template <class Settings>
void fail_if_invalid(const Entry& section, const Settings& settings) {
  std::string why;
  if (settings.IsValid(&why)) return;
  const std::string key = why.substr(0, why.find(' '));
  const Entry field = section[key.c_str()];
  (field.defined() ? field : section).fail(why);
}

void read_refine(const Entry& e, RefineSettings& r) {
  e.expect_map({"enabled", "constraints", "intervals", "substeps", "margin", "starts", "geometric_starts", "rollout_starts",
                "search_generations", "screen_intervals", "screen_limit", "screen_iterations", "screen_probe_iterations", "finalists", "finalist_gap",
                "max_iterations", "tolerance", "acceptable_tolerance", "acceptable_iterations", "max_seconds", "margin_rounds",
                "mesh_rounds", "hard_fallback", "extremal", "extremal_epsilon", "extremal_intervals", "extremal_substeps"});
  auto flag = [&](const char* key, bool& out) {
    if (!e[key].defined()) return;
    const Entry f = e.required(key);
    if (f.text() == "true") out = true;
    else if (f.text() == "false") out = false;
    else f.fail("must be true or false, got '" + f.text() + "'");
  };
  flag("enabled", r.enabled);
  flag("geometric_starts", r.geometric_starts);
  if (e["constraints"].defined()) {
    r.transcription.mode = read_enum<ConstraintMode>(e.required("constraints"), "constraints");
    if (r.transcription.mode == ConstraintMode::kSoft) r.hard_fallback = false;  // soft asked for: the soft J, whatever its clearances
  }
  if (e["extremal"].defined()) {
    r.extremal = read_enum<ExtremalUse>(e.required("extremal"), "extremal");
  }
  e.optional("extremal_epsilon", r.extremal_epsilon);
  e.optional("extremal_intervals", r.extremal_intervals);
  e.optional("extremal_substeps", r.extremal_substeps);
  e.optional("intervals", r.transcription.intervals);
  e.optional("substeps", r.transcription.substeps);
  e.optional("margin", r.transcription.margin);
  e.optional("starts", r.starts);
  e.optional("rollout_starts", r.rollout_starts);
  e.optional("search_generations", r.search_generations);
  e.optional("screen_intervals", r.screen_intervals);
  e.optional("screen_limit", r.screen_limit);
  e.optional("screen_iterations", r.screen_iterations);
  e.optional("screen_probe_iterations", r.screen_probe_iterations);
  e.optional("finalists", r.finalists);
  e.optional("finalist_gap", r.finalist_gap);
  e.optional("max_iterations", r.max_iterations);
  e.optional("tolerance", r.tolerance);
  e.optional("acceptable_tolerance", r.acceptable_tolerance);
  e.optional("acceptable_iterations", r.acceptable_iterations);
  e.optional("max_seconds", r.max_seconds);
  e.optional("margin_rounds", r.margin_rounds);
  e.optional("mesh_rounds", r.mesh_rounds);
  flag("hard_fallback", r.hard_fallback);
  fail_if_invalid(e, r);
}

Robot read_robot(const Entry& e, int index) {
  e.expect_map({"name", "model", "initial", "target", "control_lower", "control_upper"});
  Robot r;
  r.name = e["name"].defined() ? e.required("name").text() : std::string("r").append(std::to_string(index + 1));
  const Entry model = e.required("model");
  r.model = ModelRegistry::instance().find(model.text());
  if (!r.model) model.fail("unknown model '" + model.text() + "'; allowed: " + join(ModelRegistry::instance().names()));
  const int n = r.model->state_size(), m = r.model->control_size();
  const std::string states = join(r.model->state_names()), controls = join(r.model->control_names());
  r.initial = e.required("initial").vector(n, std::string(r.model->name()) + " state: " + states);
  r.target = e.required("target").vector(n, std::string(r.model->name()) + " state: " + states);
  const Entry lo = e.required("control_lower"), hi = e.required("control_upper");
  r.control_lower = lo.vector(m, std::string(r.model->name()) + " controls: " + controls);
  r.control_upper = hi.vector(m, std::string(r.model->name()) + " controls: " + controls);
  for (int i = 0; i < m; ++i)
    if (!(r.control_lower[i] < r.control_upper[i]))
      lo.fail("each lower bound must be below its upper bound; " + r.model->control_names()[i] + ": " +
              num(r.control_lower[i]) + " >= " + num(r.control_upper[i]));
  return r;
}

void read_optimizer(const Entry& e, SomaOptions& o) {
  e.expect_map({"population", "path_length", "step", "prt", "alpha", "beta", "tournament", "seed", "threads",
                "max_evaluations", "stall_generations", "target_value", "restart_generations"});
  e.optional("population", o.population);
  e.optional("path_length", o.path_length);
  e.optional("step", o.step);
  e.optional("prt", o.prt);
  e.optional("alpha", o.alpha);
  e.optional("beta", o.beta);
  e.optional("tournament", o.tournament);
  if (e["seed"].defined()) {
    o.seed = static_cast<std::uint64_t>(e.required("seed").integer(0));
  }
  e.optional("threads", o.threads);
  e.optional("max_evaluations", o.max_evaluations);
  e.optional("stall_generations", o.stall_generations);
  e.optional("target_value", o.target_value);
  e.optional("restart_generations", o.restart_generations);
  fail_if_invalid(e, o);
}

void read_islands(const Entry& e, IslandSettings& s) {
  e.expect_map({"migration_interval", "migrants", "topology"});
  e.optional("migration_interval", s.migration_interval);
  e.optional("migrants", s.migrants);
  if (e["topology"].defined()) {
    s.topology = read_enum<IslandTopology>(e.required("topology"), "topology");
  }
  fail_if_invalid(e, s);
}

void read_integrator(const Entry& e, IntegratorSettings& s) {
  e.expect_map({"type", "rtol", "atol", "max_steps", "max_step", "max_events", "rk4_dt", "output_dt", "stop_check_dt"});
  if (e["type"].defined()) {
    s.kind = read_enum<IntegratorKind>(e.required("type"), "integrator");
  }
  e.optional("rtol", s.rtol);
  e.optional("atol", s.atol);
  e.optional("max_steps", s.max_steps);
  e.optional("max_step", s.max_step);
  e.optional("max_events", s.max_events);
  e.optional("rk4_dt", s.rk4_dt);
  e.optional("output_dt", s.output_dt);
  e.optional("stop_check_dt", s.stop_check_dt);
  fail_if_invalid(e, s);
}

std::vector<CircularObstacle> read_obstacles(const Entry& top) {
  std::vector<CircularObstacle> obstacles;
  const Entry obs = top.required("obstacles");
  for (std::size_t i = 0; i < obs.sequence_size(); ++i) {
    const Entry o = obs.at(i);
    o.expect_map({"center", "radius"});
    const Eigen::VectorXd c = o.required("center").vector(2, "[x, y]");
    const double r = o.required("radius").number();
    o.positive(r, "radius");
    obstacles.push_back({c[0], c[1], r});
  }
  return obstacles;
}

// Phase constraints must hold where the robots start and where they must end.
void check_ends_clear(const Entry& robots, const std::vector<Robot>& list, const std::vector<CircularObstacle>& obstacles,
                      double d) {
  const std::size_t count = list.size();
  for (std::size_t j = 0; j < count; ++j) {
    const Robot& r = list[j];
    const int ix = r.model->position_x_index(), iy = r.model->position_y_index();
    for (const auto& [key, state] : {std::pair{"initial", &r.initial}, std::pair{"target", &r.target}})
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const CircularObstacle& o = obstacles[i];
        const double dist = std::hypot((*state)[ix] - o.x, (*state)[iy] - o.y);
        if (dist < o.radius)
          robots.at(j)[key].fail(std::string("robot '") + r.name + "' " + (std::string(key) == "initial" ? "starts" : "ends") +
                                 " inside obstacle " + std::to_string(i) + " (distance " + num(dist) +
                                 " from its centre, radius " + num(o.radius) + ")");
      }
    for (std::size_t k = 0; k < j; ++k)
      for (const char* key : {"initial", "target"}) {
        const Eigen::VectorXd& a = std::string(key) == "initial" ? list[j].initial : list[j].target;
        const Eigen::VectorXd& b = std::string(key) == "initial" ? list[k].initial : list[k].target;
        const double dist = std::hypot(a[ix] - b[list[k].model->position_x_index()],
                                       a[iy] - b[list[k].model->position_y_index()]);
        if (dist < d)
          robots.at(j)[key].fail("robots '" + list[k].name + "' and '" + r.name + "' " +
                                 (std::string(key) == "initial" ? "start" : "end") + " " + num(dist) +
                                 " apart, closer than min_distance " + num(d));
      }
  }
}

void read_cost(const Entry& top, Problem& p) {
  p.cost.epsilon = top.required("epsilon").number();
  top.positive(p.cost.epsilon, "epsilon");
  p.cost.epsilon0 = top.required("epsilon0").number();
  top.positive(p.cost.epsilon0, "epsilon0");
  const Entry w = top.required("weights");
  w.expect_map({"a", "b", "c"});
  p.cost.a = w.required("a").number();
  p.cost.b = w.required("b").number();
  p.cost.c = w.required("c").number();
  w.positive(p.cost.a, "a", true);
  w.positive(p.cost.b, "b", true);
  w.positive(p.cost.c, "c", true);
  p.cost.objective = read_enum<ObjectiveKind>(top.required("objective"), "objective");
}

// The keys both method sections share: the time-shift bounds (every simulation keeps a positive
// length) and the generations.
void read_shifts_and_generations(const Entry& e, double t_plus, double& lower, double& upper, int& generations) {
  e.optional_bounds("time_shift_bounds", lower, upper, false);
  if (!(t_plus + lower > 0.0))
    e["time_shift_bounds"].fail("t_plus + lower shift must be > 0 so every simulation has a positive length");
  e.optional("generations", generations);
  e.positive(generations, "generations", true);
}

void read_pmp(const Entry& top, Problem& p) {
  const Entry e = top.required("pmp");
  e.expect_map({"t_plus", "psi_bounds", "time_shift_bounds", "generations"});
  e.optional("t_plus", p.pmp.t_plus);
  e.positive(p.pmp.t_plus, "t_plus");
  e.optional_bounds("psi_bounds", p.pmp.psi_lower, p.pmp.psi_upper, true);
  read_shifts_and_generations(e, p.pmp.t_plus, p.pmp.shift_lower, p.pmp.shift_upper, p.pmp.generations);
}

void read_direct(const Entry& top, Problem& p) {
  const Entry e = top.required("direct");
  e.expect_map({"t_plus", "dt", "node_bounds", "time_shift_bounds", "generations"});
  e.optional("t_plus", p.direct.t_plus);
  e.positive(p.direct.t_plus, "t_plus");
  e.optional("dt", p.direct.dt);
  e.positive(p.direct.dt, "dt");
  if (p.direct.dt > p.direct.t_plus) e["dt"].fail("must not exceed t_plus");
  e.optional_bounds("node_bounds", p.direct.node_lower, p.direct.node_upper, true);
  read_shifts_and_generations(e, p.direct.t_plus, p.direct.shift_lower, p.direct.shift_upper, p.direct.generations);
}

Problem read_problem(const YAML::Node& root, const std::string& source) {
  Problem p;
  p.source = source;
  const Entry top(root, "", &p.source, root.Mark().line >= 0 ? root.Mark().line + 1 : 1);
  if (!root.IsMap()) top.fail("the file must be a YAML mapping (see docs/problem-format.md)");
  top.expect_map({"robots", "obstacles", "min_distance", "epsilon", "epsilon0", "weights", "objective", "pmp",
                  "direct", "optimizer", "integrator", "refine", "islands", "constraint_tolerance"});

  const Entry robots = top.required("robots");
  const std::size_t count = robots.sequence_size();
  if (count == 0) robots.fail("must list at least one robot");
  std::vector<Robot> list;
  for (std::size_t j = 0; j < count; ++j) list.push_back(read_robot(robots.at(j), static_cast<int>(j)));

  std::vector<CircularObstacle> obstacles = read_obstacles(top);
  const double d = top.required("min_distance").number();
  top.positive(d, "min_distance", /*allow_zero=*/true);

  check_ends_clear(robots, list, obstacles, d);
  p.group = Group(std::move(list), std::move(obstacles), d);

  read_cost(top, p);
  // The layout sets the time scale; the pmp and direct sections may override any of it.
  apply_layout_time_scale(p);
  if (top["pmp"].defined()) read_pmp(top, p);
  if (top["direct"].defined()) read_direct(top, p);
  if (top["optimizer"].defined()) read_optimizer(top.required("optimizer"), p.optimizer);
  if (top["integrator"].defined()) read_integrator(top.required("integrator"), p.integrator);
  p.refine.search_generations = default_search_generations(p.group.robot_count());
  p.refine.screen_limit = default_screen_limit(p.group.robot_count());
  p.refine.screen_probe_iterations = default_screen_probe_iterations(p.group.robot_count());
  p.refine.mesh_rounds = default_mesh_rounds(p.group.robot_count());
  if (top["refine"].defined()) read_refine(top.required("refine"), p.refine);
  if (top["islands"].defined()) read_islands(top.required("islands"), p.islands);
  top.optional("constraint_tolerance", p.constraint_tolerance);
  fail_if_problem_invalid(top, p);
  return p;
}

// What YAML allows but a problem file must not have, checked on the whole tree before any key is
// read: nesting deeper than any problem needs, keys that are not plain scalars, and a key given
// twice in one mapping (yaml-cpp would keep the first silently).
// `budget` counts the nodes visited: aliases can make a small file a tree of billions of nodes.
void check_structure(const YAML::Node& node, const std::string& source, const std::string& path, int depth,
                     long& budget) {
  const int line = node.Mark().line + 1;
  if (--budget < 0)
    throw ProblemError(source, line, "", "the file expands to more than " + std::to_string(limits::kMaxYamlNodes) +
                                               " YAML nodes (through aliases?)");
  if (depth > limits::kMaxNestingDepth)
    throw ProblemError(source, line, path, "nested deeper than " + std::to_string(limits::kMaxNestingDepth) +
                                             " levels; a problem file needs at most 4");
  if (node.IsSequence()) {
    std::size_t i = 0;
    for (const auto& item : node) check_structure(item, source, path + "[" + std::to_string(i++) + "]", depth + 1, budget);
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> seen;
  for (const auto& kv : node) {
    const int key_line = kv.first.Mark().line + 1;
    if (!kv.first.IsScalar())
      throw ProblemError(source, key_line, path, "a key must be a plain name, not a list or a mapping");
    const std::string key_path = path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar();
    const auto [it, fresh] = seen.emplace(kv.first.Scalar(), key_line);
    if (!fresh)
      throw ProblemError(source, key_line, key_path,
                         "duplicate key: given on line " + std::to_string(it->second) + " and again on line " +
                             std::to_string(key_line));
    check_structure(kv.second, source, key_path, depth + 1, budget);
  }
}

}  // namespace

Problem load_problem_from_string(const std::string& yaml, const std::string& source) {
  if (yaml.size() > static_cast<std::size_t>(limits::kMaxProblemFileBytes))
    throw ProblemError(source, 1, "", "the text is " + std::to_string(yaml.size()) + " bytes; the limit is " +
                                          std::to_string(limits::kMaxProblemFileBytes));
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::DeepRecursion& e) {
    throw ProblemError(source, e.mark.line + 1, "", "not valid YAML: nested too deeply for the parser");
  } catch (const YAML::ParserException& e) {
    throw ProblemError(source, e.mark.line + 1, "", "not valid YAML: " + e.msg);
  }
  long budget = limits::kMaxYamlNodes;
  check_structure(root, source, "", 0, budget);
  try {
    return read_problem(root, source);
  } catch (const YAML::Exception& e) {  // anything the checks above did not foresee still names the file
    throw ProblemError(source, e.mark.line + 1, "", "cannot read: " + e.msg);
  }
}

Problem load_problem(const std::string& path) {
  // Only a regular file of bounded size: a directory, a FIFO or /dev/zero would mislead, block or
  // read without end.
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0)
    throw ProblemError(path, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw ProblemError(path, 0, "", "is a directory, not a problem file");
  if (!S_ISREG(info.st_mode))
    throw ProblemError(path, 0, "", "is not a regular file (a device, FIFO or socket); give a problem file");
  if (info.st_size > limits::kMaxProblemFileBytes)
    throw ProblemError(path, 0, "", "is " + std::to_string(info.st_size) + " bytes; the limit for a problem file is " +
                                        std::to_string(limits::kMaxProblemFileBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ProblemError(path, 0, "", "cannot open the file");
  std::string text(static_cast<std::size_t>(limits::kMaxProblemFileBytes) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));  // a file that grew since stat is caught by the size check
  return load_problem_from_string(text, path);
}

}  // namespace ocp_group
