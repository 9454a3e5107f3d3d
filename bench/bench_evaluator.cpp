// Evaluations per second of the shooting evaluators on one thread, for random search vectors:
// the scalar path (evaluate(), one vector at a time) and the batch kernel at every instruction set
// this processor runs, measured side by side in one run.
//   bench_evaluator [--quick] [--paper] [--widest]
// --quick: fewer vectors; --paper: the paper's problem only; --widest: only the widest instruction
// set with angle addition, with and without the penalty-free steps (the kernel before them).
// Prints a Markdown table (median of 5 repeats, thread CPU time), the kernel's speed-up over the
// scalar path, and a digest of every result's bits: equal digests on one line of the same problem
// mean bit-identical results.
#include <fmt/core.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "bench_common.hpp"
#include "ocp_group/batch_kernel.hpp"
#include "ocp_group/example_problems.hpp"
#include "ocp_group/shooting_evaluator.hpp"

using namespace ocp_group;

namespace {

struct Row {
  double per_second = 0.0;
  long failures = 0;
  std::uint64_t digest = 0;
};

// FNV-1a over the bits of what an evaluation returns.
std::uint64_t digest(const std::vector<Evaluation>& out) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, std::size_t size) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < size; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (const Evaluation& e : out) {
    const int status = static_cast<int>(e.status);
    mix(&status, sizeof status);
    for (double v : {e.t_f, e.sum_delta, e.p_phi, e.p_chi, e.F, e.J, e.objective}) mix(&v, sizeof v);
    mix(&e.stats.steps, sizeof e.stats.steps);
  }
  return h;
}

Row scalar_path(const ShootingEvaluator& ev, const std::vector<std::vector<double>>& qs) {
  auto scratch = ev.make_scratch();
  Row row;
  std::vector<Evaluation> out(qs.size());
  const double seconds = bench::median_cpu_seconds(5, [&] {
    row.failures = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) {
      out[i] = ev.evaluate(qs[i], *scratch);
      row.failures += is_failure(out[i].status);
    }
  });
  row.per_second = qs.size() / seconds;
  row.digest = digest(out);
  return row;
}

// Batches of `batch` vectors; one batch of all is what a lane sees in the search, whose walks feed
// the lanes as their trials become ready.
Row kernel_path(const BatchKernel& kernel, const std::vector<double>& flat, int count, int d, int batch) {
  auto ws = kernel.make_workspace();
  std::vector<Evaluation> out(count);
  Row row;
  const double seconds = bench::median_cpu_seconds(5, [&] {
    for (int i = 0; i < count; i += batch) {
      const int k = std::min(batch, count - i);
      kernel.evaluate(std::span(flat).subspan(static_cast<std::size_t>(i) * d, static_cast<std::size_t>(k) * d),
                      std::span(out).subspan(i, k), *ws);
    }
    row.failures = 0;
    for (const Evaluation& e : out) row.failures += is_failure(e.status);
  });
  row.per_second = count / seconds;
  row.digest = digest(out);
  return row;
}

void measure(const std::string& label, Problem problem, Method method, double dt, int count, int batch, bool widest) {
  problem.integrator.kind = IntegratorKind::kRk4;
  problem.integrator.rk4_dt = dt;
  const auto ev = make_evaluator(problem, method);
  const auto qs = sample_uniform(ev->search_space(), count, 7);
  std::vector<double> flat;
  for (const auto& q : qs) flat.insert(flat.end(), q.begin(), q.end());
  const int M = problem.group.robot_count();
  const Row scalar = scalar_path(*ev, qs);
  auto line = [&](const std::string& path, const Row& r) {
    fmt::print("| {} | {} | rk4 dt={} | {} | {} | {:.0f} | {:.2f} | {:.2f}x | {} | {:016x} |\n", label,
               to_string(method), dt, M, path, r.per_second, 1e6 / r.per_second, r.per_second / scalar.per_second,
               r.failures, r.digest);
  };
  line("scalar evaluate()", scalar);
  auto run = [&](SimdLevel level, bool exact, bool penalty_free) {
    BatchKernelOptions options;
    options.exact_trig = exact;
    options.robot_steps = penalty_free;
    options.level = level;
    const auto kernel = BatchKernel::make(*ev, problem.integrator, options);
    std::string path =
        fmt::format("kernel {} ×{}, {}", to_string(level), lane_count(level), exact ? "angle addition" : "sincos");
    if (exact && !penalty_free) path += ", every step in full";
    line(path, kernel_path(*kernel, flat, count, ev->dimension(), batch));
  };
  if (widest) {
    run(best_simd_level(), true, false);
    run(best_simd_level(), true, true);
    return;
  }
  for (SimdLevel level : {SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    run(level, false, true);
    if (method == Method::kPmp) run(level, true, false);  // the penalty-free steps are PMP's
    run(level, true, true);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, paper_only = false, widest = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--paper") paper_only = true;
    else if (a == "--widest") widest = true;
    else {
      fmt::print(stderr, "usage: bench_evaluator [--quick] [--paper] [--widest]\n");
      return 2;
    }
  }
  const int count = quick ? 320 : 2000, batch = count;
  fmt::print("Random vectors uniform in the search box; the kernel gets them as one feed (as the walks do).\n\n");
  fmt::print(
      "| problem | method | integrator | M | path | evaluations/s | µs/evaluation | vs scalar | failed | digest |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|\n");
  for (Method method : {Method::kPmp, Method::kDirect})
    measure("paper", paper_problem(), method, 0.01, count, batch, widest);
  if (paper_only) return 0;
  for (int m : {2, 4, 8, 16})
    for (Method method : {Method::kPmp, Method::kDirect})
      measure("circle swap", circle_swap_problem(m), method, 0.01, std::max(64, count / m), batch, widest);
  fmt::print("\nThread CPU time; the scalar path is ShootingEvaluator::evaluate (RobotModel, HybridSystem).\n");
  return 0;
}
