#pragma once
// The search's hot path: RK4 shooting of a batch of search vectors, several at once in the SIMD
// lanes of one core, compiled for the concrete model structs (no virtual call, no allocation per
// step or evaluation). It exists for groups of one heading model (differential drive, unicycle)
// integrated by RK4; everything else (CVODE, other or mixed models, trajectories) takes the scalar
// path of ShootingEvaluator::evaluate, which it agrees with to rounding (tests/test_batch_kernel.cpp).
// The instruction set is chosen at run time, so one binary runs on any x86-64 processor.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/problem/integrator_settings.hpp"

namespace ocp_group {

class ShootingEvaluator;

enum class SimdLevel { kSse2, kAvx2, kAvx512 };  // 2, 4, 8 lanes of doubles
const char* to_string(SimdLevel level);
SimdLevel best_simd_level();  // the widest this processor runs
bool simd_level_supported(SimdLevel level);
int lane_count(SimdLevel level);
// sin and cos of `count` values by the kernels' own polynomial (for tests).
void lane_sincos(SimdLevel level, const double* x, double* s, double* c, int count);

struct BatchKernelOptions {
  // Carry (cos θ, sin θ) across the steps of the PMP system by angle addition (θ̇ = ω is constant
  // over a step under sample and hold) instead of a sincos at every stage.
  bool exact_trig = true;
  std::optional<SimdLevel> level;  // default: best_simd_level()
  // Integrate a step in which no collision term can be non-zero in any lane robot by robot, with
  // the zero terms left out (PMP with exact trigonometry, groups of 2, 4, 8 or 16). Bit-identical to
  // the full step, which false forces (kept for the tests and the benchmark's side-by-side column).
  bool robot_steps = true;
};

// A supply of search vectors that may grow as results come in (a walk's next step depends on its
// last): next() hands out the next ready vector and a tag, false when none is ready now; done()
// receives each result, in any order. A vector must stay valid until its done().
class EvaluationFeed {
 public:
  virtual ~EvaluationFeed() = default;
  virtual bool next(std::span<const double>& q, int& tag) = 0;
  virtual void done(int tag, const Evaluation& e) = 0;
};

// Everything one thread's batches need, sized once.
class BatchWorkspace {
 public:
  virtual ~BatchWorkspace() = default;
};

class BatchKernel {
 public:
  // Null when the evaluator's problem has no lane kernel (see above). The kernel keeps a reference
  // to the evaluator, which must outlive it.
  static std::unique_ptr<BatchKernel> make(const ShootingEvaluator& evaluator, const IntegratorSettings& settings,
                                           const BatchKernelOptions& options = {});
  virtual ~BatchKernel() = default;
  virtual SimdLevel level() const = 0;
  virtual std::unique_ptr<BatchWorkspace> make_workspace() const = 0;
  // qs holds out.size() search vectors one after the other. Fills out as evaluate() would, without
  // trajectory; a vector's result does not depend on the batch it comes in.
  virtual void evaluate(std::span<const double> qs, std::span<Evaluation> out, BatchWorkspace& workspace) const = 0;
  // The same for a feed: a lane takes the next vector as soon as its last one finishes.
  virtual void evaluate(EvaluationFeed& feed, BatchWorkspace& workspace) const = 0;
};

}  // namespace ocp_group
