#include "ocp_group/evaluation/replay_verdict.hpp"

#include <fmt/core.h>

#include <cmath>

namespace ocp_group {

ReplayTolerances replay_tolerances(const Problem& p, ConstraintMode mode) {
  ReplayTolerances t;
  t.epsilon = p.cost.epsilon;
  t.constraint_relative = mode == ConstraintMode::kHard ? 0.0 : p.constraint_tolerance;
  t.constraint_absolute = mode == ConstraintMode::kHard ? kHardClearanceTolerance : 0.0;
  return t;
}

std::string ReplayVerdict::describe() const {
  std::string out;
  for (const std::string& f : findings) out += (out.empty() ? "" : "; ") + f;
  return out;
}

int ReplayVerdict::rank() const {
  if (!simulated) return 0;
  if (!reached) return 1;
  if (!kept) return 2;
  if (!consistent) return 3;
  return 4;
}

ReplayVerdict judge_replay(const Problem& p, ConstraintMode mode, Verification& v) {
  const ReplayTolerances table = replay_tolerances(p, mode);
  ReplayVerdict r;
  r.simulated = v.simulated;
  if (!v.simulated) {
    r.findings.push_back(v.message.empty() ? std::string("the independent simulation failed") : v.message);
    return r;
  }
  r.J = v.J;
  v.constraints.tolerance = table.constraint_relative;
  v.constraints.absolute = table.constraint_absolute;
  v.constraints.d = p.group.min_distance();
  r.reached = v.terminal_error < table.epsilon;
  r.kept = !v.constraints.violated();
  r.consistent = v.discrepancies.empty();
  if (!r.reached)
    r.findings.push_back(fmt::format("the replay misses the targets: sum of terminal errors {:.6g} >= epsilon {:g}",
                                     v.terminal_error, table.epsilon));
  if (!r.kept) r.findings.push_back(v.constraints.describe(p.group));
  if (!r.consistent) {
    std::string d = "the independent simulation differs";
    for (const std::string& x : v.discrepancies) d += ": " + x;
    r.findings.push_back(d);
  }
  r.outcome = !r.reached ? ReplayOutcome::kTargetMissed
              : !r.kept  ? ReplayOutcome::kConstraintsViolated
              : !r.consistent ? ReplayOutcome::kUnverified
                              : ReplayOutcome::kSound;
  return r;
}

bool replay_at_least_as_good(const ReplayVerdict& c, const ReplayVerdict& inc, const ReplayTolerances& table,
                             std::string* why) {
  const auto say = [&](std::string text) {
    if (why) *why = std::move(text);
    return false;
  };
  if (c.rank() < inc.rank())
    return say(fmt::format("its replay is worse ({}) than the result it would replace{}", c.describe(),
                           inc.findings.empty() ? std::string() : " (" + inc.describe() + ")"));
  if (c.rank() > inc.rank()) return true;
  if (c.simulated && inc.simulated && c.J > inc.J + table.J_relative * std::abs(inc.J))
    return say(fmt::format("its verified J {:.6g} is {:.3g}% above the verified J {:.6g} of the result it would "
                           "replace (tolerance {:g}%)",
                           c.J, 100.0 * (c.J - inc.J) / std::abs(inc.J), inc.J, 100.0 * table.J_relative));
  return true;
}

}  // namespace ocp_group
