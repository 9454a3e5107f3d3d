// The RK4 shooting kernel over W search vectors at once, one per SIMD lane. Included by
// lanes_<isa>.cpp with OCP_LANE_NS (the namespace of that instruction set) and OCP_LANES defined.
//
// It reproduces integrate_rk4 (src/evaluation/integrator.cpp) on the IndirectSystem / ControlledStateSystem
// right-hand sides operation by operation: sample and hold of the PMP modes at the step start, the
// early stop on the step grid, the penalty integrals as two extra states. Branches become masks; a
// lane whose vector has finished is refilled with the next one before the next step, so lanes never
// wait for each other. Every lane runs the same instructions, so a vector's result does not depend
// on its lane, its batch or its neighbours.
#include <immintrin.h>  // only intrinsics: always inlined, nothing the linker could merge

#include "lane_kernels.hpp"

namespace ocp_group::models {
struct DifferentialDrive;
struct Unicycle;
}  // namespace ocp_group::models

namespace ocp_group::lanes::OCP_LANE_NS {

#include "lane_math.inc"

#include "lane_heading.inc"
#include "lane_storage.inc"
#include "lane_penalties.inc"
#include "lane_pmp.inc"
#include "lane_direct.inc"

// Σ_j ‖x^j − x^{j,f}‖ − ε, as Group::terminal_error_sum.
template <int R>
OCP_INLINE V stop_function(const LaneProblem& p, const V* z) {
  const int robots = R > 0 ? R : p.robots;
  V sum{};
  for (int j = 0; j < robots; ++j) {
    V s{};
    for (int i = 0; i < 3; ++i) {
      const V e = z[3 * j + i] - p.target[3 * j + i];
      s += e * e;
    }
    sum += vsqrt(s);
  }
  return sum - p.epsilon;
}

// The stop function where a lane may stop. On the step grid only its sign matters, and Σδ ≥ δ_j:
// when in every checked lane some robot alone is farther than ε from its target, no lane stops and
// the square roots are skipped (the value returned is then positive, as Σδ − ε is).
template <int R, class Mask>
OCP_INLINE V early_stop_function(const LaneProblem& p, const V* z, Mask check) {
  if (p.continuous_stop) return stop_function<R>(p, z);  // the interpolation needs the value
  const int robots = R > 0 ? R : p.robots;
  const double far2 = p.epsilon * p.epsilon * (1.0 + 1e-12);
  auto far = V{} > 1.0;  // all false
  for (int j = 0; j < robots; ++j) {
    V s{};
    for (int i = 0; i < 3; ++i) {
      const V e = z[3 * j + i] - p.target[3 * j + i];
      s += e * e;
    }
    far = far | (s > far2);
  }
  if (!any(check & (far == 0))) return splat(1.0);
  return stop_function<R>(p, z);
}

template <int R>
OCP_INLINE double stop_function_lane(const LaneProblem& p, const V* z, int l) {
  const int robots = R > 0 ? R : p.robots;
  double sum = 0.0;
  for (int j = 0; j < robots; ++j) {
    double s = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = get(z[3 * j + i], l) - p.target[3 * j + i];
      s += e * e;
    }
    sum += __builtin_sqrt(s);
  }
  return sum - p.epsilon;
}

template <class System, int R>
void integrate(const LaneProblem& p, LaneFeed& feed, double* work) {
  constexpr double kTiny = 1e-12;  // as integrate_rk4
  Carver carve{work};
  System sys(p, carve);
  const int zs = System::kSize > 0 ? System::kSize : sys.size(), n = R > 0 ? 3 * R : p.n;
  const int integrals = sys.integrals();
  Store<System::kSize> z_, z0_, k_, acc_, tmp_;
  V* z = z_.data(carve, zs);
  V* z0 = z0_.data(carve, zs);
  V* k = k_.data(carve, zs);
  V* acc = acc_.data(carve, zs);
  V* tmp = tmp_.data(carve, zs);
  double* state = reinterpret_cast<double*>(carve.take((n + 2 + W - 1) / W));
  for (int i = 0; i < zs; ++i) z[i] = z0[i] = V{};
  V t{}, t_end{}, g0{};
  V active{};  // 1 in the lanes that hold a vector (busy), else 0
  int vec[W], step[W];
  bool busy[W];
  for (int l = 0; l < W; ++l) {
    vec[l] = -1;
    step[l] = 0;
    busy[l] = false;
  }

  auto finish = [&](int l, int status, double t_final, long steps) {
    busy[l] = false;
    active = put(active, l, 0.0);
    LaneOutcome o;
    o.status = status;
    o.steps = steps;
    o.t_final = t_final;
    for (int c = 0; c < n; ++c) state[c] = get(z[c], l);
    state[n] = get(z[integrals], l);
    state[n + 1] = get(z[integrals + 1], l);
    feed.done(feed.context, vec[l], o, state);
  };
  // Puts the next vector that needs at least one step into lane l.
  auto refill = [&](int l) {
    const double* q;
    int tag;
    while (feed.next(feed.context, &q, &tag)) {
      vec[l] = tag;
      const double te = sys.load(l, q, z);
      step[l] = 0;
      const double g = stop_function_lane<R>(p, z, l);
      if (g < 0.0) {
        finish(l, kEarlyStop, 0.0, 0);
        continue;
      }
      if (!(0.0 < te - kTiny)) {
        finish(l, kTimeLimit, te, 0);
        continue;
      }
      t = put(t, l, 0.0);
      t_end = put(t_end, l, te);
      g0 = put(g0, l, g);
      busy[l] = true;
      active = put(active, l, 1.0);
      return;
    }
  };

  while (true) {
    bool running = false;
    for (int l = 0; l < W; ++l) {
      if (!busy[l]) refill(l);
      running |= busy[l];
    }
    if (!running) break;
    V grid;
    for (int l = 0; l < W; ++l) grid[l] = p.grid[step[l] < p.steps ? step[l] : p.steps - 1];
    const V h_grid = select(grid < 0.0, -grid, grid);
    const V remaining = t_end - t;
    const V h = select(remaining < h_grid, remaining, h_grid);
    const auto check = (grid < 0.0) | (t + h >= t_end - kTiny);
    if (p.continuous_stop)
      for (int i = 0; i < zs; ++i) z0[i] = z[i];
    const V t_full = t + h;
    Liveness live;
    find_live_terms<R>(p, z, active != 0.0, live);
    V finite_probe{};  // x·0 is NaN exactly when x is not finite
    // Without a live collision term the robots of a PMP step are independent but for the obstacle
    // integral: the step goes robot by robot, bit-identical to the full step below.
    if (System::kRobotSteps && sys.robot_by_robot(live)) {
      sys.robot_steps(z, h, finite_probe, live);
    } else {
      sys.begin_step(z, h, t);
      const V half = 0.5 * h, sixth = h / 6.0;
      const V t_half = t + 0.5 * h;
      // k1 + 2k2 + 2k3 + k4 summed as it comes, in the scalar path's order.
      sys.rhs(0, t, z, k, live);
      for (int i = 0; i < zs; ++i) {
        acc[i] = k[i];
        tmp[i] = z[i] + half * k[i];
      }
      sys.rhs(1, t_half, tmp, k, live);
      for (int i = 0; i < zs; ++i) {
        acc[i] = acc[i] + 2.0 * k[i];
        tmp[i] = z[i] + half * k[i];
      }
      sys.rhs(2, t_half, tmp, k, live);
      for (int i = 0; i < zs; ++i) {
        acc[i] = acc[i] + 2.0 * k[i];
        tmp[i] = z[i] + h * k[i];
      }
      sys.rhs(3, t_full, tmp, k, live);
      for (int i = 0; i < zs; ++i) {
        z[i] += sixth * (acc[i] + k[i]);
        finite_probe += z[i] * 0.0;
      }
    }
    sys.end_step(z);
    const auto bad = finite_probe != finite_probe;
    const V g1 = select(check, early_stop_function<R>(p, z, check), splat(1.0));
    const auto early = (g1 < 0.0) & (bad == 0);
    V t_final = t_full;
    if (p.continuous_stop && any(early)) {
      // Place the crossing of Σδ = ε by linear interpolation inside the step.
      const V s = g0 / (g0 - g1);
      for (int i = 0; i < zs; ++i) z[i] = select(early, z0[i] + s * (z[i] - z0[i]), z[i]);
      t_final = select(early, t + s * h, t_full);
    }
    g0 = g1;
    const V t_start = t;
    t = t_full;
    const auto time_up = (t < t_end - kTiny) == 0;
    if (any(bad | early | time_up)) {
      for (int l = 0; l < W; ++l) {
        if (!busy[l]) continue;
        const long steps = step[l] + 1;
        if (bad[l]) finish(l, kNonFinite, get(t_start, l), steps);
        else if (early[l]) finish(l, kEarlyStop, get(t_final, l), steps);
        else if (time_up[l]) finish(l, kTimeLimit, get(t_end, l), steps);
      }
    }
    for (int l = 0; l < W; ++l) ++step[l];
  }
}

template <class Model, int R>
void run_sized(const LaneProblem& p, LaneFeed& feed, double* work) {
  if (p.scheme == Scheme::kPmp)
    integrate<PmpLanes<Model, R>, R>(p, feed, work);
  else
    integrate<DirectLanes<Model, R>, R>(p, feed, work);
}

// Groups of 2, 4, 8 and 16 robots get a kernel with the size fixed at compile time; others the
// same kernel with the size read at run time.
template <class Model>
void run_model(const LaneProblem& p, LaneFeed& feed, double* work) {
  switch (p.robots) {
    case 2: return run_sized<Model, 2>(p, feed, work);
    case 4: return run_sized<Model, 4>(p, feed, work);
    case 8: return run_sized<Model, 8>(p, feed, work);
    case 16: return run_sized<Model, 16>(p, feed, work);
    default: return run_sized<Model, 0>(p, feed, work);
  }
}

// The entry points of this instruction set (see lane_kernels.hpp).
int lane_count() { return W; }
long workspace_doubles(const LaneProblem& p) { return work_doubles(p); }
void evaluate(const LaneProblem& p, LaneFeed& feed, double* work) {
  if (p.model == HeadingModel::kDifferentialDrive)
    run_model<HeadingLanes<models::DifferentialDrive>>(p, feed, work);
  else
    run_model<HeadingLanes<models::Unicycle>>(p, feed, work);
}
void sincos(const double* x, double* s, double* c, int count) {
  for (int i = 0; i < count; i += W) {
    V xv{}, sv, cv;
    for (int l = 0; l < W && i + l < count; ++l) xv[l] = x[i + l];
    vsincos(xv, sv, cv);
    for (int l = 0; l < W && i + l < count; ++l) {
      s[i + l] = sv[l];
      c[i + l] = cv[l];
    }
  }
}

}  // namespace ocp_group::lanes::OCP_LANE_NS
