// Evaluations per second of the shooting evaluators on one thread, for random search vectors:
// the scalar path (evaluate(), one vector at a time) and the batch kernel at every instruction set
// this processor runs, measured side by side in one run.
//   bench_evaluator [--quick] [--kernel-only]
// Prints a Markdown table (median of 5 repeats, thread CPU time) and the kernel's speed-up over the
// scalar path.
#include <fmt/core.h>

#include <cmath>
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
};

Row scalar_path(const ShootingEvaluator& ev, const std::vector<std::vector<double>>& qs) {
  auto scratch = ev.make_scratch();
  Row row;
  double sink = 0.0;
  const double seconds = bench::median_cpu_seconds(5, [&] {
    row.failures = 0;
    for (const auto& q : qs) {
      const Evaluation e = ev.evaluate(q, *scratch);
      sink += e.objective;
      row.failures += is_failure(e.status);
    }
  });
  if (!std::isfinite(sink)) fmt::print("(non-finite objective seen)\n");  // keeps the work observable
  row.per_second = qs.size() / seconds;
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
  return row;
}

void measure(const std::string& label, Problem problem, Method method, double dt, int count, int batch) {
  problem.integrator.kind = IntegratorKind::kRk4;
  problem.integrator.rk4_dt = dt;
  const auto ev = make_evaluator(problem, method);
  const auto qs = sample_uniform(ev->search_space(), count, 7);
  std::vector<double> flat;
  for (const auto& q : qs) flat.insert(flat.end(), q.begin(), q.end());
  const int M = problem.group.robot_count();
  const Row scalar = scalar_path(*ev, qs);
  auto line = [&](const std::string& path, const Row& r) {
    fmt::print("| {} | {} | rk4 dt={} | {} | {} | {:.0f} | {:.2f} | {:.2f}x | {} |\n", label, to_string(method), dt, M,
               path, r.per_second, 1e6 / r.per_second, r.per_second / scalar.per_second, r.failures);
  };
  line("scalar evaluate()", scalar);
  for (SimdLevel level : {SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    for (bool exact : {false, true}) {
      const auto kernel = BatchKernel::make(*ev, problem.integrator, {exact, level});
      const std::string path =
          fmt::format("kernel {} ×{}, {}", to_string(level), lane_count(level), exact ? "angle addition" : "sincos");
      line(path, kernel_path(*kernel, flat, count, ev->dimension(), batch));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int count = quick ? 320 : 2000, batch = count;
  fmt::print("Random vectors uniform in the search box; the kernel gets them as one feed (as the walks do).\n\n");
  fmt::print("| problem | method | integrator | M | path | evaluations/s | µs/evaluation | vs scalar | failed |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|\n");
  for (Method method : {Method::kPmp, Method::kDirect}) measure("paper", paper_problem(), method, 0.01, count, batch);
  for (int m : {2, 4, 8, 16})
    for (Method method : {Method::kPmp, Method::kDirect})
      measure("circle swap", circle_swap_problem(m), method, 0.01, std::max(64, count / m), batch);
  fmt::print("\nThread CPU time; the scalar path is ShootingEvaluator::evaluate (RobotModel, HybridSystem).\n");
  return 0;
}
