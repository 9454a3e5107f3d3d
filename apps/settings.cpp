#include "settings.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/problem/run_overrides.hpp"

namespace ocp_group::app {

namespace {

// A whole integer in [lo, hi], or an error naming the option: never cut to size.
long long parse_integer(const char* option, const std::string& text, long long lo, long long hi) {
  long long v = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
    throw std::invalid_argument(fmt::format("{}: must be an integer in [{}, {}], got '{}'", option, lo, hi, text));
  return v;
}

// A finite number in [lo, hi], written whole (no trailing text, no nan or inf), or an error naming the option.
double parse_real(const char* option, const std::string& text, double lo, double hi) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v < lo || v > hi)
    throw std::invalid_argument(fmt::format("{}: must be a finite number in [{}, {}], got '{}'", option, lo, hi, text));
  return v;
}

std::vector<double> parse_vector(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      throw std::invalid_argument("--evaluate: '" + item + "' is not a number");
    }
    if (item.find_first_not_of(" \t", used) != std::string::npos)
      throw std::invalid_argument("--evaluate: '" + item + "' is not a number");
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument("--evaluate: the vector is empty; give q1,q2,... or leave the option out");
  return out;
}

// The options given, as overrides of `problem`'s file; the seeds of every run must stay below 2^63.
RunOverrides overrides_of(const CommandLine& l, const Problem& problem) {
  constexpr long long kMax = std::numeric_limits<long long>::max();
  RunOverrides o;
  if (!l.seed_text.empty()) o.seed = static_cast<std::uint64_t>(parse_integer("--seed", l.seed_text, 0, kMax));
  const std::uint64_t first_seed = o.seed.value_or(problem.optimizer.seed);
  if (l.runs > 1 && first_seed > static_cast<std::uint64_t>(kMax) - static_cast<std::uint64_t>(l.runs - 1))
    throw std::invalid_argument(fmt::format("--seed: the seeds of {} runs must stay below 2^63", l.runs));
  if (!l.max_evaluations_text.empty()) o.max_evaluations = parse_integer("--max-evaluations", l.max_evaluations_text, 0, kMax);
  if (l.threads >= 0) o.threads = l.threads;
  if (l.restart_generations >= 0) o.restart_generations = l.restart_generations;
  if (l.generations >= 0) o.generations = l.generations;
  if (!l.integrator_name.empty()) o.integrator = l.integrator_name;
  if (!l.objective_name.empty()) o.objective = l.objective_name;
  if (!l.refine_name.empty()) o.refine = l.refine_name;
  if (!l.constraints_name.empty()) o.constraints = l.constraints_name;
  if (l.margin_given) o.margin = parse_real("--margin", l.margin_text, 0.0, 1e3);
  if (!l.extremal_name.empty()) o.extremal = l.extremal_name;
  if (l.intervals > 0) o.intervals = l.intervals;
  if (l.starts > 0) o.starts = l.starts;
  if (l.screen_intervals >= 0) o.screen_intervals = l.screen_intervals;
  if (l.processes > 0) o.processes = l.processes;
  if (l.clearance_tolerance >= 0.0) o.clearance_tolerance = l.clearance_tolerance;
  return o;
}

}  // namespace

Settings resolve_settings(const CommandLine& line, int ranks) {
  Settings s;
  s.method = parse_method(line.method_name);
  s.problem = load_problem(line.problem_path);
  apply_overrides(s.problem, s.method, overrides_of(line, s.problem));  // checked by the same rules as the file
  // IPOPT's solves use the cores as processes (one per thread unless --processes says); not under
  // MPI, whose ranks must not fork.
  if (line.processes <= 0) s.problem.refine.processes = ranks > 1 ? 1 : s.problem.optimizer.resolved_threads();
  if (line.evaluating) {
    s.given = parse_vector(line.evaluate_text);
    const auto evaluator = make_evaluator(s.problem, s.method);
    if (std::string why; !evaluator->IsAdmissible(s.given, &why)) throw std::invalid_argument("--evaluate: " + why);
  }
  return s;
}

}  // namespace ocp_group::app
