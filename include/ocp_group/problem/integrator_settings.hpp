#pragma once
// How the evaluators integrate their ODEs.
#include <string>

#include "ocp_group/support/enum_names.hpp"

namespace ocp_group {

enum class IntegratorKind { kCvode, kRk4 };
template <>
struct EnumNames<IntegratorKind> {
  static constexpr std::array<std::pair<IntegratorKind, const char*>, 2> table{
      {{IntegratorKind::kCvode, "cvode"}, {IntegratorKind::kRk4, "rk4"}}};
};

struct IntegratorSettings {
  // RK4 with sample and hold searches as well as CVODE at a tenth of the cost (docs/results.md);
  // every result is verified by CVODE at rtol 1e-10 either way.
  IntegratorKind kind = IntegratorKind::kRk4;
  double rtol = 1e-6;      // CVODE relative tolerance
  double atol = 1e-8;      // CVODE absolute tolerance
  long max_steps = 20000;  // CVODE steps per evaluation
  double max_step = 0.1;   // CVODE's largest step, so that no early stop is stepped over
  int max_events = 500;    // control switches (CVODE root returns) per evaluation
  double rk4_dt = 0.01;    // fixed step of RK4
  double output_dt = 0.01; // sample spacing of recorded trajectories (CVODE); RK4 records every step
  // The early stop Σδ < ε is tested at multiples of this (the paper's step, see docs/method.md);
  // 0 tests it continuously, so that Σδ(t_f) = ε exactly.
  double stop_check_dt = 0.01;

  bool IsValid(std::string* why) const;
};

inline const char* to_string(IntegratorKind kind) { return enum_name(kind); }

}  // namespace ocp_group
