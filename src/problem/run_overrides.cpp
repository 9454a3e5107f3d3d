#include "ocp_group/problem/run_overrides.hpp"

#include <limits>
#include <optional>
#include <stdexcept>

namespace ocp_group {

namespace {

// The enum value named `value`, or std::invalid_argument naming the option and the allowed names.
template <class E>
E choose(const char* option, const std::string& value) {
  if (const std::optional<E> e = enum_from_name<E>(value)) return *e;
  throw std::invalid_argument(std::string(option) + ": must be one of " + enum_allowed<E>() + ", got '" + value + "'");
}

template <class T>
void check_range(const char* option, const std::optional<T>& v, T lo, T hi) {
  if (v && !(*v >= lo && *v <= hi))  // NaN is outside every range
    throw std::invalid_argument(std::string(option) + ": must be in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(*v));
}

}  // namespace

Method parse_method(const std::string& name) {
  return choose<Method>("method", name);
}

void apply_overrides(Problem& problem, Method method, const RunOverrides& o, const std::string& context) {
  constexpr long long kMaxLong = std::numeric_limits<long long>::max();
  check_range<long long>("max_evaluations", o.max_evaluations, 0, kMaxLong);
  check_range("threads", o.threads, 0, 1024);
  check_range("restart_generations", o.restart_generations, 0, std::numeric_limits<int>::max());
  check_range("generations", o.generations, 0, std::numeric_limits<int>::max());
  check_range("intervals", o.intervals, 2, 5000);
  check_range("screen_intervals", o.screen_intervals, 0, 5000);
  check_range("processes", o.processes, 1, 256);
  check_range("starts", o.starts, 1, 64);
  check_range("margin", o.margin, 0.0, 1e3);
  check_range("clearance_tolerance", o.clearance_tolerance, 0.0, 0.999999);
  if (o.seed && *o.seed > static_cast<std::uint64_t>(kMaxLong))
    throw std::invalid_argument("seed: must be in [0, 2^63 - 1], got " + std::to_string(*o.seed));

  if (o.seed) problem.optimizer.seed = *o.seed;
  if (o.max_evaluations) problem.optimizer.max_evaluations = *o.max_evaluations;
  if (o.threads) problem.optimizer.threads = *o.threads;
  if (o.restart_generations) problem.optimizer.restart_generations = *o.restart_generations;
  if (o.generations) {  // an explicit budget is the search's, with or without refinement
    (method == Method::kPmp ? problem.pmp.generations : problem.direct.generations) = *o.generations;
    problem.refine.search_generations = 0;
  }
  if (o.integrator)
    problem.integrator.kind = choose<IntegratorKind>("integrator", *o.integrator);
  if (o.objective)
    problem.cost.objective = choose<ObjectiveKind>("objective", *o.objective);
  if (o.refine) {
    if (*o.refine != "nlp" && *o.refine != "none")
      throw std::invalid_argument("refine: must be one of nlp, none, got '" + *o.refine + "'");
    problem.refine.enabled = *o.refine == "nlp";
  }
  if (o.constraints)
    problem.refine.transcription.mode = choose<ConstraintMode>("constraints", *o.constraints);
  if (o.constraints) problem.refine.hard_fallback = *o.constraints == "hard";  // soft asked for: the soft J alone
  if (o.margin) problem.refine.transcription.margin = *o.margin;
  if (o.clearance_tolerance) problem.constraint_tolerance = *o.clearance_tolerance;
  if (o.extremal) problem.refine.extremal = choose<ExtremalUse>("extremal", *o.extremal);
  if (o.intervals) problem.refine.transcription.intervals = *o.intervals;
  if (o.starts) problem.refine.starts = *o.starts;
  if (o.screen_intervals) problem.refine.screen_intervals = *o.screen_intervals;
  if (o.processes) problem.refine.processes = *o.processes;
  // The overrides are checked by the same rules as the file.
  if (std::string why; !problem.IsValid(&why)) throw std::invalid_argument(context + ": " + why);
}

}  // namespace ocp_group
