// Optimizer overhead and thread speed-up.
//   bench_soma [--quick]
// 1. Overhead: µs per evaluation of the modified SOMA on a trivial objective (sum of squares, 11-D).
// 2. Speed-up: the paper's PMP objective with 1 and 2 threads, same seed, measured side by side.
#include <fmt/core.h>

#include <string>

#include "bench_common.hpp"
#include "ocp_group/search/evaluator_objective.hpp"
#include "ocp_group/problem/example_problems.hpp"

using namespace ocp_group;

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  SearchSpace box;
  box.lower = Eigen::VectorXd::Constant(11, -1.0);
  box.upper = Eigen::VectorXd::Constant(11, 1.0);
  box.sphere_size = 6;
  const FunctionObjective trivial([](std::span<const double> q) {
    double s = 0.0;
    for (double v : q) s += v * v;
    return s;
  });
  SomaOptions o;
  o.threads = 1;
  o.generations = quick ? 20 : 200;
  long long evals = 0;
  const double overhead = bench::median_seconds(5, [&] { evals = ModifiedSoma(o).evolve(trivial, box).evaluations; });
  fmt::print("optimizer overhead: {:.3f} µs per evaluation ({} evaluations, trivial 11-D objective, 1 thread)\n",
             1e6 * overhead / evals, evals);

  const Problem paper = paper_problem();
  o.generations = quick ? 4 : 16;
  for (IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kCvode}) {
    Problem p = paper;
    p.integrator.kind = kind;
    const auto ev = make_evaluator(p, Method::kPmp);
    const EvaluatorObjective obj(*ev);
    double t[3] = {0, 0, 0};
    double best[3] = {0, 0, 0};
    for (int threads : {1, 2}) {
      o.threads = threads;
      t[threads] = bench::median_seconds(3, [&] { best[threads] = ModifiedSoma(o).evolve(obj, ev->search_space()).best_value; });
    }
    fmt::print("paper PMP objective, {}: 1 thread {:.3f} s, 2 threads {:.3f} s, speed-up {:.2f}x ({} evaluations; "
               "same best value: {})\n",
               to_string(kind), t[1], t[2], t[1] / t[2], o.planned_evaluations(), best[1] == best[2] ? "yes" : "NO");
  }
  return 0;
}
