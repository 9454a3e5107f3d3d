// CVODE (Adams–Moulton with fixed-point iteration: the problems are not stiff) driving a
// HybridSystem. Modes are frozen between events; root finding locates each switch and the early
// stop, and the solver is re-initialised there, so steps never collapse at a discontinuity.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "ocp_group/evaluation/integrator.hpp"

namespace ocp_group {

struct CvodeWorkspace::Impl {
  int n = 0;
  int switch_roots = 0;
  IntegratorSettings settings;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  SUNNonlinearSolver nls = nullptr;
  HybridSystem* system = nullptr;
  std::vector<int> roots_found;
  std::vector<int> root_direction;
  bool rhs_non_finite = false;

  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string("CVODE set-up failed in ") + what + " (flag " +
                                           std::to_string(flag) + ")");
  }

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    double* dz = N_VGetArrayPointer(ydot);
    self->system->rhs(t, N_VGetArrayPointer(y), dz);
    for (int i = 0; i < self->n; ++i)
      if (!std::isfinite(dz[i])) {
        self->rhs_non_finite = true;
        return -1;  // unrecoverable: CVode returns CV_RHSFUNC_FAIL
      }
    return 0;
  }

  static int roots(realtype t, N_Vector y, realtype* g, void* data) {
    auto* self = static_cast<Impl*>(data);
    const double* z = N_VGetArrayPointer(y);
    self->system->switch_roots(t, z, g);
    // With a stop grid the early stop is tested at the grid points instead (see integrate()).
    g[self->switch_roots] = self->settings.stop_check_dt > 0.0 ? 1.0 : self->system->stop_function(z);
    return 0;
  }

  static void silent(int, const char*, const char*, char*, void*) {}

  struct Run;
};

CvodeWorkspace::CvodeWorkspace(int size, int switch_roots, const IntegratorSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.n = size;
  w.switch_roots = switch_roots;
  w.settings = settings;
  Impl::check(SUNContext_Create(nullptr, &w.ctx), "SUNContext_Create");
  w.y = N_VNew_Serial(size, w.ctx);
  if (!w.y) throw std::runtime_error("CVODE set-up failed in N_VNew_Serial");
  N_VConst(0.0, w.y);
  w.mem = CVodeCreate(CV_ADAMS, w.ctx);
  if (!w.mem) throw std::runtime_error("CVODE set-up failed in CVodeCreate");
  Impl::check(CVodeInit(w.mem, &Impl::rhs, 0.0, w.y), "CVodeInit");
  Impl::check(CVodeSetUserData(w.mem, &w), "CVodeSetUserData");
  Impl::check(CVodeSStolerances(w.mem, settings.rtol, settings.atol), "CVodeSStolerances");
  Impl::check(CVodeSetMaxNumSteps(w.mem, settings.max_steps), "CVodeSetMaxNumSteps");
  Impl::check(CVodeSetMaxStep(w.mem, settings.max_step), "CVodeSetMaxStep");
  Impl::check(CVodeSetErrHandlerFn(w.mem, &Impl::silent, nullptr), "CVodeSetErrHandlerFn");
  w.nls = SUNNonlinSol_FixedPoint(w.y, 0, w.ctx);
  if (!w.nls) throw std::runtime_error("CVODE set-up failed in SUNNonlinSol_FixedPoint");
  Impl::check(CVodeSetNonlinearSolver(w.mem, w.nls), "CVodeSetNonlinearSolver");
  Impl::check(CVodeRootInit(w.mem, switch_roots + 1, &Impl::roots), "CVodeRootInit");
  w.roots_found.assign(switch_roots + 1, 0);
  w.root_direction.assign(switch_roots + 1, 0);
  w.root_direction[switch_roots] = -1;  // the early stop counts only when Σδ − ε falls through 0
  Impl::check(CVodeSetRootDirection(w.mem, w.root_direction.data()), "CVodeSetRootDirection");
  Impl::check(CVodeSetNoInactiveRootWarn(w.mem), "CVodeSetNoInactiveRootWarn");
}

CvodeWorkspace::~CvodeWorkspace() {
  if (!impl_) return;
  if (impl_->mem) CVodeFree(&impl_->mem);
  if (impl_->nls) SUNNonlinSolFree(impl_->nls);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->ctx) SUNContext_Free(&impl_->ctx);
}

// One integrate() call on a workspace: the state CVODE holds, the trajectory, the statistics and
// the breakpoints passed so far.
struct CvodeWorkspace::Impl::Run {
  static constexpr double kTiny = 1e-12;
  Impl& w;
  HybridSystem& system;
  std::vector<double>& z;
  double t_end;
  Trajectory* trajectory;
  double* y;  // CVODE's state
  std::span<const double> bps;
  std::size_t bp = 0;  // the first breakpoint not passed
  IntegrationOutcome out;

  Run(Impl& workspace, HybridSystem& s, std::vector<double>& state, double end, Trajectory* rows)
      : w(workspace), system(s), z(state), t_end(end), trajectory(rows), y(N_VGetArrayPointer(workspace.y)),
        bps(s.breakpoints()) {}

  void record(double t) {
    if (!trajectory) return;
    std::vector<double> row;
    system.record(t, y, row);
    trajectory->rows.push_back(std::move(row));
  }
  void harvest_stats() {
    long int steps = 0, fevals = 0;
    CVodeGetNumSteps(w.mem, &steps);
    CVodeGetNumRhsEvals(w.mem, &fevals);
    out.stats.steps += steps;
    out.stats.rhs_evaluations += fevals;
  }
  IntegrationOutcome finish(EvaluationStatus status, double t, std::string message = {}) {
    harvest_stats();
    out.status = status;
    out.t_final = t;
    out.message = std::move(message);
    std::copy(y, y + w.n, z.begin());
    return out;
  }
  // The next time CVODE must stop at: the next breakpoint after t, or the end.
  double next_stop(double t) {
    while (bp < bps.size() && bps[bp] <= t + kTiny) ++bp;
    return bp < bps.size() ? std::min(bps[bp], t_end) : t_end;
  }
  int restart(double t) {
    harvest_stats();
    int flag = CVodeReInit(w.mem, t, w.y);
    if (flag >= 0) flag = CVodeSetStopTime(w.mem, next_stop(t));
    return flag;
  }
  IntegrationOutcome failure(int flag, double t) {
    if (flag == CV_TOO_MUCH_WORK) return finish(EvaluationStatus::kTooMuchWork, t, "CVODE: too much work");
    if (w.rhs_non_finite || flag == CV_RHSFUNC_FAIL)
      return finish(EvaluationStatus::kNonFinite, t, "CVODE: non-finite right-hand side");
    return finish(EvaluationStatus::kSolverError, t, "CVODE failed with flag " + std::to_string(flag));
  }
  // A root CVODE returned at t: the early stop ends the integration; a switch changes the modes and
  // restarts the solver (nothing returned) unless the events are too many.
  std::optional<IntegrationOutcome> at_root(double t) {
    CVodeGetRootInfo(w.mem, w.roots_found.data());
    if (w.roots_found[w.switch_roots] != 0) {
      record(t);
      return finish(EvaluationStatus::kEarlyStop, t);
    }
    system.on_switch(t, y, w.roots_found.data());
    if (++out.stats.events > w.settings.max_events)
      return finish(EvaluationStatus::kTooManyEvents, t, "more control switches than max_events");
    record(t);
    if (restart(t) < 0) return finish(EvaluationStatus::kSolverError, t, "CVodeReInit failed");
    return std::nullopt;
  }
  // CVODE reached its stop time at t: the end, or a breakpoint, after which it restarts.
  std::optional<IntegrationOutcome> at_stop_time(double t, double tstop) {
    if (tstop >= t_end - kTiny) {
      record(t);
      return finish(EvaluationStatus::kTimeLimit, t_end);
    }
    // A breakpoint: the right-hand side has a kink here, so start afresh.
    system.set_modes_from_state(t, y);
    record(t);
    if (restart(t) < 0) return finish(EvaluationStatus::kSolverError, t, "CVodeReInit failed");
    return std::nullopt;
  }
  IntegrationOutcome march();
};

IntegrationOutcome CvodeWorkspace::Impl::Run::march() {
  double t = 0.0;
  double next_sample = trajectory ? w.settings.output_dt : t_end;
  // The early stop is tested at every multiple of stop_check_dt, as a fixed-step integrator would:
  // CVODE returns there by interpolation, without restarting. (Root finding on Σδ − ε, used when
  // stop_check_dt = 0, can step over a dip below ε that is shorter than one step.)
  const double grid = w.settings.stop_check_dt;
  long check_index = 1;
  double next_check = grid > 0.0 ? grid : t_end;
  while (true) {
    const double tstop = next_stop(t);
    double tout = trajectory ? std::min(next_sample, tstop) : tstop;
    if (grid > 0.0) tout = std::min(tout, next_check);
    realtype tret = t;
    const int flag = CVode(w.mem, tout, w.y, &tret, CV_NORMAL);
    t = tret;
    if (flag < 0) return failure(flag, t);
    long int steps_now = 0;
    CVodeGetNumSteps(w.mem, &steps_now);
    if (out.stats.steps + steps_now > w.settings.max_steps)
      return finish(EvaluationStatus::kTooMuchWork, t, "CVODE: step budget per evaluation exhausted");
    if (flag == CV_ROOT_RETURN) {
      if (std::optional<IntegrationOutcome> end = at_root(t)) return *end;
      continue;
    }
    if (grid > 0.0 && t >= next_check - kTiny) {
      next_check = static_cast<double>(++check_index) * grid;
      if (system.stop_function(y) < 0.0) {
        record(t);
        return finish(EvaluationStatus::kEarlyStop, t);
      }
    }
    if (trajectory && t >= next_sample - kTiny) {
      if (t < tstop - kTiny) record(t);
      next_sample += w.settings.output_dt;
    }
    if (t >= tstop - kTiny)
      if (std::optional<IntegrationOutcome> end = at_stop_time(t, tstop)) return *end;
  }
}

IntegrationOutcome CvodeWorkspace::integrate(HybridSystem& system, std::vector<double>& z, double t_end,
                                             Trajectory* trajectory) {
  Impl& w = *impl_;
  if (system.size() != w.n || system.switch_root_count() != w.switch_roots)
    throw std::logic_error("CvodeWorkspace used with a system of another shape");
  w.system = &system;
  w.rhs_non_finite = false;
  Impl::Run run(w, system, z, t_end, trajectory);
  std::copy(z.begin(), z.end(), run.y);
  system.set_modes_from_state(0.0, run.y);
  run.record(0.0);
  if (system.stop_function(run.y) < 0.0) return run.finish(EvaluationStatus::kEarlyStop, 0.0);
  if (int flag = CVodeReInit(w.mem, 0.0, w.y); flag < 0 || CVodeSetStopTime(w.mem, run.next_stop(0.0)) < 0)
    return run.finish(EvaluationStatus::kSolverError, 0.0, "CVodeReInit failed");
  return run.march();
}

}  // namespace ocp_group
