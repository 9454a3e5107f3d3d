#include "ocp_group/extremal/extremal_continuation.hpp"

#include <algorithm>

namespace ocp_group {

bool ContinuationSettings::IsValid(std::string* why) const {
  const auto fail = [&](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!(initial_step > 0.0 && initial_step <= 1.0)) return fail("initial_step must be in (0, 1]");
  if (!(min_step > 0.0 && min_step <= initial_step)) return fail("min_step must be in (0, initial_step]");
  if (!(growth >= 1.0)) return fail("growth must be at least 1");
  return true;
}

ContinuationResult continue_extremal(const std::function<ShootingProblem(double)>& family, const ExtremalGuess& guess,
                                     const ContinuationSettings& settings) {
  ContinuationResult out;
  if (!settings.IsValid(&out.message)) return out;
  const auto solve = [&](double lambda, const ExtremalGuess& from) {
    const ShootingProblem p = family(lambda);
    IndirectShootingResult r = solve_indirect_shooting(p.group, p.a, p.b, from, p.settings);
    ++out.solves;
    out.newton_iterations += r.iterations;
    return r;
  };
  out.extremal = solve(0.0, guess);
  if (!out.extremal.converged) {
    out.message = "no extremal at the family's start: " + out.extremal.message;
    return out;
  }
  double step = settings.initial_step;
  while (out.reached < 1.0) {
    const double next = std::min(1.0, out.reached + step);
    IndirectShootingResult r = solve(next, guess_from(out.extremal));
    if (r.converged) {
      out.extremal = std::move(r);
      out.reached = next;
      step *= settings.growth;
    } else if ((step *= 0.5) < settings.min_step) {
      out.message = "the step fell below min_step at lambda = " + std::to_string(out.reached) + ": " + r.message;
      return out;
    }
  }
  out.converged = true;
  return out;
}

}  // namespace ocp_group
