// Evaluations per second of the shooting evaluators on one thread, for random search vectors.
//   bench_evaluator [--quick]
// Prints a Markdown table: problem, method, integrator, M, evaluations/s (median of 5 repeats).
#include <fmt/core.h>

#include <cmath>
#include <string>

#include "bench_common.hpp"
#include "ocp_group/example_problems.hpp"
#include "ocp_group/shooting_evaluator.hpp"

using namespace ocp_group;

namespace {

void measure(const std::string& label, Problem problem, Method method, IntegratorKind kind, double dt, int count) {
  problem.integrator.kind = kind;
  problem.integrator.rk4_dt = dt;
  const auto evaluator = make_evaluator(problem, method);
  const auto qs = sample_uniform(evaluator->search_space(), count, 7);
  auto scratch = evaluator->make_scratch();
  long failures = 0;
  double sink = 0.0;
  const double seconds = bench::median_seconds(5, [&] {
    failures = 0;
    for (const auto& q : qs) {
      const Evaluation e = evaluator->evaluate(q, *scratch);
      sink += e.objective;
      failures += is_failure(e.status);
    }
  });
  const std::string integrator = kind == IntegratorKind::kCvode ? "cvode" : fmt::format("rk4 dt={}", dt);
  fmt::print("| {} | {} | {} | {} | {:.0f} | {:.1f} | {} |\n", label, to_string(method), integrator,
             problem.group.robot_count(), count / seconds, 1e6 * seconds / count, failures);
  if (!std::isfinite(sink)) fmt::print("(non-finite objective seen)\n");  // keeps the work observable
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int count = quick ? 200 : 2000;
  fmt::print("| problem | method | integrator | M | evaluations/s | µs/evaluation | failed |\n");
  fmt::print("|---|---|---|---|---|---|---|\n");
  for (Method method : {Method::kPmp, Method::kDirect}) {
    measure("paper", paper_problem(), method, IntegratorKind::kCvode, 0.01, count);
    measure("paper", paper_problem(), method, IntegratorKind::kRk4, 0.01, count);
    measure("paper", paper_problem(), method, IntegratorKind::kRk4, 0.001, count / 10);
  }
  for (int m : {2, 4, 8}) {
    measure("circle swap", circle_swap_problem(m), Method::kPmp, IntegratorKind::kCvode, 0.01, count / m);
    measure("circle swap", circle_swap_problem(m), Method::kPmp, IntegratorKind::kRk4, 0.01, count / m);
  }
  return 0;
}
