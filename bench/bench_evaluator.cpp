// Evaluations per second of the shooting evaluators on one thread, for random search vectors:
// the scalar path (evaluate(), one vector at a time) and the batch kernel at every instruction set
// this processor runs, measured side by side in one run.
//   bench_evaluator [--quick] [--paper] [--widest] [--repeats N]
// --quick: fewer vectors; --paper: the paper's problem only; --widest: only the widest instruction
// set with angle addition (PMP: with and without the robot-by-robot steps); --repeats: default 5.
// Prints a Markdown table (median of the repeats, thread CPU time; the paths of one problem are
// timed interleaved, repeat by repeat), the speed-up over the scalar path, and a digest of every
// result's bits: equal digests on lines of the same problem mean bit-identical results.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <memory>
#include <string>

#include "ocp_group/evaluation/batch_kernel.hpp"
#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"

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

// One way of evaluating the vectors: a pass over all of them into out.
struct Path {
  std::string name;
  std::function<void(std::vector<Evaluation>&)> pass;
};

// Times the paths interleaved (repeat r runs every path once, in turn), so that a change in the
// machine's load hits every path alike; the median over `repeats` per path, thread CPU time.
std::vector<Row> time_interleaved(const std::vector<Path>& paths, int count, int repeats) {
  auto now = [] {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  std::vector<std::vector<double>> seconds(paths.size());
  std::vector<std::vector<Evaluation>> out(paths.size(), std::vector<Evaluation>(count));
  for (int r = 0; r < repeats; ++r)
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const double start = now();
      paths[i].pass(out[i]);
      seconds[i].push_back(now() - start);
    }
  std::vector<Row> rows(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::sort(seconds[i].begin(), seconds[i].end());
    rows[i].per_second = count / seconds[i][seconds[i].size() / 2];
    for (const Evaluation& e : out[i]) rows[i].failures += is_failure(e.status);
    rows[i].digest = digest(out[i]);
  }
  return rows;
}

void measure(const std::string& label, Problem problem, Method method, double dt, int count, int batch, bool widest,
             int repeats) {
  problem.integrator.kind = IntegratorKind::kRk4;
  problem.integrator.rk4_dt = dt;
  const auto ev = make_evaluator(problem, method);
  const auto qs = sample_uniform(ev->search_space(), count, 7);
  std::vector<double> flat;
  for (const auto& q : qs) flat.insert(flat.end(), q.begin(), q.end());
  const int M = problem.group.robot_count(), d = ev->dimension();
  std::vector<Path> paths;
  auto scratch = ev->make_scratch();
  paths.push_back({"scalar evaluate()", [&](std::vector<Evaluation>& out) {
                     for (int i = 0; i < count; ++i) out[i] = ev->evaluate(qs[i], *scratch);
                   }});
  std::vector<std::unique_ptr<BatchKernel>> kernels;
  std::vector<std::unique_ptr<BatchWorkspace>> workspaces;
  auto add = [&](SimdLevel level, bool exact, bool robot_steps) {
    BatchKernelOptions options;
    options.exact_trig = exact;
    options.robot_steps = robot_steps;
    options.level = level;
    kernels.push_back(BatchKernel::make(*ev, problem.integrator, options));
    workspaces.push_back(kernels.back()->make_workspace());
    const BatchKernel& kernel = *kernels.back();
    BatchWorkspace& ws = *workspaces.back();
    std::string name =
        fmt::format("kernel {} ×{}, {}", to_string(level), lane_count(level), exact ? "angle addition" : "sincos");
    if (exact && method == Method::kPmp) name += robot_steps ? ", robot by robot" : ", every step in full";
    // Batches of `batch` vectors; one batch of all is what the lanes see in the search, whose walks
    // feed them as their trials become ready.
    paths.push_back({name, [&, batch](std::vector<Evaluation>& out) {
                       for (int i = 0; i < count; i += batch) {
                         const int k = std::min(batch, count - i);
                         kernel.evaluate(std::span(flat).subspan(static_cast<std::size_t>(i) * d,
                                                                 static_cast<std::size_t>(k) * d),
                                         std::span(out).subspan(i, k), ws);
                       }
                     }});
  };
  for (SimdLevel level : {SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level) || (widest && level != best_simd_level())) continue;
    if (!widest) add(level, false, true);
    if (method == Method::kPmp) add(level, true, false);  // the robot-by-robot steps are PMP's
    add(level, true, true);
  }
  const std::vector<Row> rows = time_interleaved(paths, count, repeats);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Row& r = rows[i];
    fmt::print("| {} | {} | rk4 dt={} | {} | {} | {:.0f} | {:.2f} | {:.2f}x | {} | {:016x} |\n", label,
               to_string(method), dt, M, paths[i].name, r.per_second, 1e6 / r.per_second,
               r.per_second / rows[0].per_second, r.failures, r.digest);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, paper_only = false, widest = false;
  int repeats = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--paper") paper_only = true;
    else if (a == "--widest") widest = true;
    else if (a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else {
      fmt::print(stderr, "usage: bench_evaluator [--quick] [--paper] [--widest] [--repeats N]\n");
      return 2;
    }
  }
  const int count = quick ? 320 : 2000, batch = count;
  fmt::print("Random vectors uniform in the search box; the kernel gets them as one feed (as the walks do).\n\n");
  fmt::print(
      "| problem | method | integrator | M | path | evaluations/s | µs/evaluation | vs scalar | failed | digest |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|\n");
  for (Method method : {Method::kPmp, Method::kDirect})
    measure("paper", paper_problem(), method, 0.01, count, batch, widest, repeats);
  if (paper_only) return 0;
  for (int m : {2, 4, 8, 16})
    for (Method method : {Method::kPmp, Method::kDirect})
      measure("circle swap", circle_swap_problem(m), method, 0.01, std::max(64, count / m), batch, widest, repeats);
  fmt::print("\nThread CPU time; the scalar path is ShootingEvaluator::evaluate (RobotModel, HybridSystem).\n");
  return 0;
}
