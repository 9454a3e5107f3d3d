#include "ocp_group/evaluation/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ocp_group/evaluation/rk4_step.hpp"
#include "ocp_group/support/work_limits.hpp"

namespace ocp_group {


const char* to_string(EvaluationStatus status) {
  switch (status) {
    case EvaluationStatus::kEarlyStop: return "early_stop";
    case EvaluationStatus::kTimeLimit: return "time_limit";
    case EvaluationStatus::kTooMuchWork: return "too_much_work";
    case EvaluationStatus::kTooManyEvents: return "too_many_events";
    case EvaluationStatus::kNonFinite: return "non_finite";
    case EvaluationStatus::kSolverError: return "solver_error";
  }
  return "unknown";
}

bool IntegratorSettings::IsValid(std::string* why) const {
  std::ostringstream err;
  if (!(rtol > 0.0 && rtol < 1.0)) err << "rtol must be in (0, 1), got " << rtol << "; ";
  if (!(atol > 0.0)) err << "atol must be > 0, got " << atol << "; ";
  if (max_steps < 1 || max_steps > limits::kMaxCvodeSteps)
    err << "max_steps must be in [1, " << limits::kMaxCvodeSteps << "], got " << max_steps << "; ";
  if (!(max_step > 0.0 && std::isfinite(max_step))) err << "max_step must be > 0, got " << max_step << "; ";
  if (max_events < 0) err << "max_events must be >= 0, got " << max_events << "; ";
  if (!(rk4_dt > 0.0 && rk4_dt <= 1.0)) err << "rk4_dt must be in (0, 1], got " << rk4_dt << "; ";
  if (!(output_dt > 0.0 && std::isfinite(output_dt))) err << "output_dt must be > 0, got " << output_dt << "; ";
  if (!(stop_check_dt >= 0.0 && std::isfinite(stop_check_dt))) err << "stop_check_dt must be >= 0 (0 = continuous), got " << stop_check_dt << "; ";
  const std::string s = err.str();
  if (why) *why = s.empty() ? "" : s.substr(0, s.size() - 2);
  return s.empty();
}

namespace {
bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
void record_row(HybridSystem& system, double t, const std::vector<double>& z, Trajectory* trajectory) {
  if (!trajectory) return;
  std::vector<double> row;
  system.set_modes_from_state(t, z.data());
  system.record(t, z.data(), row);
  trajectory->rows.push_back(std::move(row));
}
}  // namespace

IntegrationOutcome integrate_rk4(HybridSystem& system, std::vector<double>& z, double t_end,
                                 const IntegratorSettings& settings, Trajectory* trajectory) {
  IntegrationOutcome out;
  const int n = system.size();
  Rk4Buffers<std::vector<double>> b(n);
  std::vector<double> z0(n);
  const std::span<const double> bps = system.breakpoints();
  std::size_t bp = 0;
  double t = 0.0;
  record_row(system, t, z, trajectory);
  double g0 = system.stop_function(z.data());
  if (g0 < 0.0) {
    out.status = EvaluationStatus::kEarlyStop;
    return out;
  }
  constexpr double kTiny = 1e-12;
  while (t < t_end - kTiny) {
    while (bp < bps.size() && bps[bp] <= t + kTiny) ++bp;
    double h = std::min(settings.rk4_dt, t_end - t);
    if (bp < bps.size()) h = std::min(h, bps[bp] - t);
    const double grid = settings.stop_check_dt;
    const double next_check = grid > 0.0 ? (std::floor(t / grid + 1e-9) + 1.0) * grid : t_end;
    h = std::min(h, next_check - t);
    const bool check_here = grid == 0.0 || std::abs(t + h - next_check) < kTiny || t + h >= t_end - kTiny;
    z0 = z;
    // Sample and hold: the modes are chosen at the start of the step and kept over it, as a digital
    // controller would, so each step integrates a smooth right-hand side.
    system.set_modes_from_state(t, z.data());
    rk4_step(
        [&](int stage, const double* zs, double* dz) {
          system.rhs(stage == 0 ? t : stage == 3 ? t + h : t + 0.5 * h, zs, dz);
          ++out.stats.rhs_evaluations;
        },
        z, b, 0.5 * h, h, h / 6.0);
    ++out.stats.steps;
    if (!all_finite(z)) {
      out.status = EvaluationStatus::kNonFinite;
      out.t_final = t;
      out.message = "non-finite state in RK4 step";
      return out;
    }
    const double g1 = check_here ? system.stop_function(z.data()) : 1.0;
    if (g1 < 0.0) {
      out.status = EvaluationStatus::kEarlyStop;
      if (settings.stop_check_dt == 0.0) {
        // Continuous test: place the crossing of Σδ = ε by linear interpolation inside the step.
        const double s = g0 / (g0 - g1);
        for (int i = 0; i < n; ++i) z[i] = z0[i] + s * (z[i] - z0[i]);
        out.t_final = t + s * h;
      } else {
        out.t_final = t + h;
      }
      record_row(system, out.t_final, z, trajectory);
      return out;
    }
    g0 = g1;
    t += h;
    record_row(system, t, z, trajectory);
  }
  out.t_final = t_end;
  out.status = EvaluationStatus::kTimeLimit;
  return out;
}

Integrator::Integrator(const IntegratorSettings& settings, int size, int switch_roots) : settings_(settings) {
  if (settings.kind == IntegratorKind::kCvode) cvode_ = std::make_unique<CvodeWorkspace>(size, switch_roots, settings);
}

IntegrationOutcome Integrator::integrate(HybridSystem& system, std::vector<double>& z, double t_end,
                                         Trajectory* trajectory) {
  return cvode_ ? cvode_->integrate(system, z, t_end, trajectory)
                : integrate_rk4(system, z, t_end, settings_, trajectory);
}

}  // namespace ocp_group
