#pragma once
// Integrates a HybridSystem from t = 0 to at most t_end, stopping early when stop_function < 0.
#include <memory>
#include <vector>

#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/evaluation/hybrid_system.hpp"
#include "ocp_group/problem/integrator_settings.hpp"

namespace ocp_group {

struct IntegrationOutcome {
  EvaluationStatus status = EvaluationStatus::kSolverError;
  double t_final = 0.0;
  IntegrationStats stats;
  std::string message;
};

// CVODE's memory for one thread; created once and re-initialised per evaluation.
class CvodeWorkspace {
 public:
  CvodeWorkspace(int size, int switch_roots, const IntegratorSettings& settings);
  ~CvodeWorkspace();
  CvodeWorkspace(const CvodeWorkspace&) = delete;
  CvodeWorkspace& operator=(const CvodeWorkspace&) = delete;

  IntegrationOutcome integrate(HybridSystem& system, std::vector<double>& z, double t_end,
                               Trajectory* trajectory);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Classical fourth-order Runge–Kutta with fixed step; modes follow the state at every stage.
IntegrationOutcome integrate_rk4(HybridSystem& system, std::vector<double>& z, double t_end,
                                 const IntegratorSettings& settings, Trajectory* trajectory);

// The integrator the settings choose, with its workspace: what one evaluator scratch holds.
class Integrator {
 public:
  Integrator(const IntegratorSettings& settings, int size, int switch_roots);
  IntegrationOutcome integrate(HybridSystem& system, std::vector<double>& z, double t_end, Trajectory* trajectory);

 private:
  IntegratorSettings settings_;
  std::unique_ptr<CvodeWorkspace> cvode_;  // null for RK4
};

}  // namespace ocp_group
