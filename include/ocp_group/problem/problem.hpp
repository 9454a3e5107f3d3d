#pragma once
// A complete problem: the group, the functional, the per-method settings, the optimizer and the
// integrator. Built by load_problem() (problem_loader.hpp) or by hand.
#include <string>

#include "ocp_group/problem/group.hpp"
#include "ocp_group/problem/integrator_settings.hpp"
#include "ocp_group/optimizer/island_settings.hpp"
#include "ocp_group/problem/refine_settings.hpp"
#include "ocp_group/optimizer/soma_options.hpp"

namespace ocp_group {

enum class ObjectiveKind { kTime, kTerminal };  // SPEC §2: minimise J = t_f + F, or F alone
enum class Method { kPmp, kDirect };
template <>
struct EnumNames<ObjectiveKind> {
  static constexpr std::array<std::pair<ObjectiveKind, const char*>, 2> table{
      {{ObjectiveKind::kTime, "time"}, {ObjectiveKind::kTerminal, "terminal"}}};
};
template <>
struct EnumNames<Method> {
  static constexpr std::array<std::pair<Method, const char*>, 2> table{{{Method::kPmp, "pmp"}, {Method::kDirect, "direct"}}};
};

struct CostSettings {
  double a = 2.0;  // weight of the obstacle penalty
  double b = 2.0;  // weight of the collision penalty
  double c = 1.0;  // weight of the terminal error
  double epsilon = 0.01;   // early stop when Σδ < ε (40)
  double epsilon0 = 0.1;   // half width of the special-mode band |σ| < ε₀ (51)-(54)
  ObjectiveKind objective = ObjectiveKind::kTime;
  // False with a message naming every bad value by its problem-file key.
  bool IsValid(std::string* why) const;
};

// The functional of SPEC §2 from its parts, the one place its weights meet its terms:
// P_φ = a·∫Σμ²(φ), P_χ = b·∫Σμ²(χ), F = c·Σδ + P_φ + P_χ, J = t_f + F.
struct CostValue {
  double p_phi = 0.0, p_chi = 0.0, F = 0.0, J = 0.0;
};
// From the penalties already weighted (P_φ, P_χ).
CostValue weighted_cost(const CostSettings& w, double t_f, double sum_delta, double p_phi, double p_chi);
// From the unweighted integrals ∫Σμ²(φ) and ∫Σμ²(χ).
inline CostValue cost_value(const CostSettings& w, double t_f, double sum_delta, double obstacle_integral,
                            double collision_integral) {
  return weighted_cost(w, t_f, sum_delta, w.a * obstacle_integral, w.b * collision_integral);
}

struct PmpSettings {
  double t_plus = 3.5;
  double psi_lower = -1.0, psi_upper = 1.0;
  double shift_lower = -2.0, shift_upper = 1.0;  // q_T
  int generations = 256;
  // Special-mode values are searched within the control bounds.
  double horizon() const { return t_plus + shift_upper; }  // the longest simulation
  bool IsValid(std::string* why) const;
};

struct DirectSettings {
  double t_plus = 2.5;
  double dt = 0.25;  // node spacing Δt
  double node_lower = -20.0, node_upper = 20.0;
  double shift_lower = -0.8, shift_upper = 0.8;  // q_T
  int generations = 1024;
  int node_count() const;  // K = ⌊t⁺/Δt⌋ + 1; meaningful only when IsValid()
  double horizon() const { return t_plus + shift_upper; }
  bool IsValid(std::string* why) const;
};

struct Problem {
  std::string source;  // file it came from, for messages
  Group group;
  CostSettings cost;
  PmpSettings pmp;
  DirectSettings direct;
  SomaOptions optimizer;
  IntegratorSettings integrator;
  RefineSettings refine;  // the NLP stage after the search (--refine none turns it off)
  IslandSettings islands; // the island model of a search over several MPI ranks (mpirun -np P)
  // `solved` needs every phase constraint kept on the verified trajectory within this fraction of
  // its own size: penetration ≤ tolerance·r_i into obstacle i, robot distance ≥ (1 − tolerance)·d.
  // See docs/method.md, "Constraint tolerance".
  double constraint_tolerance = 0.05;

  // Everything the loader checks, for a Problem built in code as well: the group (robots, names,
  // obstacles, start and end clear of the constraints), every settings struct, and the bounds on
  // work of work_limits.hpp. The message starts with the problem-file key path of the first bad
  // value, e.g. "direct.dt: ...". The evaluators and solve() refuse an invalid problem.
  bool IsValid(std::string* why) const;
};

inline const char* to_string(ObjectiveKind kind) { return enum_name(kind); }
inline const char* to_string(Method method) { return enum_name(method); }

}  // namespace ocp_group
