#pragma once
// The settings a run may override on top of a problem file: what the command's options
// (apps/settings.cpp) and the Python module's solve() keyword arguments (python/) both change, mapped
// onto Problem fields in one place.
#include <cstdint>
#include <optional>
#include <string>

#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

struct RunOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<long long> max_evaluations;
  std::optional<int> threads, restart_generations, intervals, starts, screen_intervals;
  std::optional<int> processes;    // the refinement's worker processes (RefineSettings::processes)
  std::optional<int> generations;  // the search's budget, with or without refinement
  std::optional<double> margin;
  std::optional<double> clearance_tolerance;  // Problem::constraint_tolerance
  std::optional<std::string> integrator;   // cvode | rk4
  std::optional<std::string> objective;    // time | terminal
  std::optional<std::string> refine;       // nlp | none
  std::optional<std::string> constraints;  // soft | hard (soft asked for: no hard fallback)
  std::optional<std::string> extremal;     // auto | always | never
};

// "pmp" or "direct"; std::invalid_argument otherwise ("method: must be pmp or direct, got 'x'").
Method parse_method(const std::string& name);

// Applies the overrides to `problem` for `method`. A word outside its choices or a number outside
// its range is a std::invalid_argument naming the option; the result is then checked by the same
// rules as a problem file (Problem::IsValid), its message prefixed by `context`.
void apply_overrides(Problem& problem, Method method, const RunOverrides& overrides,
                     const std::string& context = "with the command line's options");

}  // namespace ocp_group
