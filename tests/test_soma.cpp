// The modified SOMA: reproducibility across thread counts, parameter checks, evaluation counts,
// the sphere constraint, and convergence on known problems.
#include <catch2/catch.hpp>

#include <atomic>
#include <mutex>

#include "ocp_group/search/evaluator_objective.hpp"
#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/evaluation/indirect_evaluator.hpp"
#include "test_helpers.hpp"

using namespace ocp_group;

namespace {

SearchSpace box(int d, double lo, double hi, int sphere = 0) {
  SearchSpace s;
  s.lower = Eigen::VectorXd::Constant(d, lo);
  s.upper = Eigen::VectorXd::Constant(d, hi);
  s.sphere_size = sphere;
  return s;
}

double rastrigin(std::span<const double> q) {
  double s = 10.0 * q.size();
  for (double v : q) s += v * v - 10.0 * std::cos(2 * M_PI * v);
  return s;
}

}  // namespace

TEST_CASE("same seed gives an identical log and result for 1 2 and 8 threads and any batch", "[soma]") {
  SomaOptions o;
  o.generations = 15;
  o.seed = 42;
  o.restart_generations = 3;  // restarts are batched too
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(6, -5.12, 5.12, 2);
  std::vector<SomaResult> results;
  for (int threads : {1, 2, 8})
    for (int batch : {0, 1, 5, 32}) {
      o.threads = threads;
      o.batch = batch;
      results.push_back(ModifiedSoma(o).evolve(f, s));
    }
  for (const SomaResult& r : results) {
    REQUIRE(r.best == results[0].best);
    REQUIRE(r.best_value == results[0].best_value);
    REQUIRE(r.evaluations == results[0].evaluations);
    REQUIRE(r.log.size() == results[0].log.size());
    for (std::size_t g = 0; g < r.log.size(); ++g) {
      REQUIRE(r.log[g].best == results[0].log[g].best);
      REQUIRE(r.log[g].median == results[0].log[g].median);
      REQUIRE(r.log[g].evaluations == results[0].log[g].evaluations);
    }
  }
  REQUIRE(results.back().threads == 8);
}

TEST_CASE("the indirect objective is reproducible across thread counts", "[soma][threads]") {
  const Problem p = paper_problem();
  const IndirectEvaluator ev(p);
  const EvaluatorObjective obj(ev);
  SomaOptions o;
  o.generations = 2;
  o.population = 8;
  o.seed = 7;
  o.threads = 1;
  const SomaResult a = ModifiedSoma(o).evolve(obj, ev.search_space());
  o.threads = 2;
  const SomaResult b = ModifiedSoma(o).evolve(obj, ev.search_space());
  REQUIRE(a.best == b.best);
  REQUIRE(a.best_value == b.best_value);
}

TEST_CASE("the batch kernel's search is bit-identical across threads and batch sizes", "[soma][threads][batch]") {
  for (Method method : {Method::kPmp, Method::kDirect}) {
    Problem p = paper_problem();
    p.integrator.kind = IntegratorKind::kRk4;
    const auto ev = make_evaluator(p, method);
    REQUIRE(ev->batch_kernel());
    const EvaluatorObjective obj(*ev);
    SomaOptions o;
    o.generations = 3;
    o.seed = 11;
    std::vector<SomaResult> runs;
    for (int threads : {1, 2})
      for (int batch : {0, 1, 3, 8, 32}) {
        o.threads = threads;
        o.batch = batch;
        runs.push_back(ModifiedSoma(o).evolve(obj, ev->search_space()));
      }
    for (const SomaResult& r : runs) {
      REQUIRE(r.best == runs[0].best);
      REQUIRE(r.best_value == runs[0].best_value);
      for (std::size_t g = 0; g < r.log.size(); ++g) REQUIRE(r.log[g].median == runs[0].log[g].median);
    }
  }
}

TEST_CASE("different seeds give different runs", "[soma]") {
  SomaOptions o;
  o.generations = 5;
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(5, -5.12, 5.12);
  o.seed = 1;
  const SomaResult a = ModifiedSoma(o).evolve(f, s);
  o.seed = 2;
  const SomaResult b = ModifiedSoma(o).evolve(f, s);
  REQUIRE(a.best != b.best);
  REQUIRE(a.log[0].median != b.log[0].median);
}

TEST_CASE("every bad parameter is refused with its name", "[soma]") {
  const std::vector<std::pair<std::function<void(SomaOptions&)>, std::string>> bad = {
      {[](SomaOptions& o) { o.population = 1; }, "population"},
      {[](SomaOptions& o) { o.generations = -1; }, "generations"},
      {[](SomaOptions& o) { o.step = 0.0; }, "step"},
      {[](SomaOptions& o) { o.step = -0.1; }, "step"},
      {[](SomaOptions& o) { o.path_length = 0.0; }, "path_length"},
      {[](SomaOptions& o) { o.path_length = 0.1; }, "path_length"},  // shorter than one step
      {[](SomaOptions& o) { o.prt = 1.5; }, "prt"},
      {[](SomaOptions& o) { o.prt = -0.1; }, "prt"},
      {[](SomaOptions& o) { o.alpha = 1.0; }, "alpha"},
      {[](SomaOptions& o) { o.alpha = -0.2; }, "alpha"},
      {[](SomaOptions& o) { o.beta = 1.2; }, "beta"},
      {[](SomaOptions& o) { o.beta = -0.01; }, "beta"},
      {[](SomaOptions& o) { o.tournament = 0; }, "tournament"},
      {[](SomaOptions& o) { o.threads = -1; }, "threads"},
      {[](SomaOptions& o) { o.max_evaluations = -5; }, "max_evaluations"},
      {[](SomaOptions& o) { o.max_evaluations = 10; }, "max_evaluations"},  // below the population
      {[](SomaOptions& o) { o.stall_generations = -1; }, "stall_generations"},
      {[](SomaOptions& o) { o.restart_generations = -2; }, "restart_generations"},
      {[](SomaOptions& o) { o.batch = -1; }, "batch"},
      {[](SomaOptions& o) { o.target_value = std::nan(""); }, "target_value"},
  };
  for (const auto& [spoil, name] : bad) {
    SomaOptions o;
    spoil(o);
    std::string why;
    REQUIRE_FALSE(o.IsValid(&why));
    REQUIRE_THAT(why, Catch::Contains(name));
    REQUIRE_THROWS_WITH(ModifiedSoma(o), Catch::Contains(name));
  }
  SomaOptions good;
  std::string why;
  REQUIRE(good.IsValid(&why));
  REQUIRE(why.empty());
  // A bad search space is refused by evolve().
  SearchSpace s = box(3, 1.0, -1.0);
  REQUIRE_THROWS_WITH(ModifiedSoma(good).evolve(FunctionObjective(rastrigin), s), Catch::Contains("bounds"));
}

TEST_CASE("the paper's settings make exactly 294 944 and 1179680 evaluations", "[soma]") {
  SomaOptions o;  // paper defaults
  REQUIRE(o.steps_per_walk() == 36);
  REQUIRE(o.planned_evaluations() == 294944);
  o.generations = 1024;
  REQUIRE(o.planned_evaluations() == 1179680);
  // And a real run counts them: a cheap objective with the paper's budget.
  o.generations = 256;
  o.threads = 2;
  std::atomic<long long> calls{0};
  const FunctionObjective f([&](std::span<const double> q) {
    calls.fetch_add(1);
    return q[0] * q[0];
  });
  const SomaResult r = ModifiedSoma(o).evolve(f, box(11, -1, 1, 6));
  REQUIRE(r.evaluations == 294944);
  REQUIRE(calls.load() == 294944);
  REQUIRE(r.log.size() == 257);
  REQUIRE(r.stop == SomaStop::kGenerations);
}

TEST_CASE("every evaluated point keeps its sphere block on the unit sphere", "[soma]") {
  std::mutex m;
  double worst = 0.0;
  const FunctionObjective f([&](std::span<const double> q) {
    double n2 = 0.0;
    for (int i = 0; i < 6; ++i) n2 += q[i] * q[i];
    std::lock_guard lock(m);
    worst = std::max(worst, std::abs(std::sqrt(n2) - 1.0));
    for (int i = 6; i < 11; ++i) REQUIRE((q[i] >= -2.0 && q[i] <= 3.0));
    return rastrigin(q);
  });
  SomaOptions o;
  o.generations = 10;
  SearchSpace s = box(11, -2.0, 3.0, 6);
  s.lower.head(6).setConstant(-1.0);
  s.upper.head(6).setConstant(1.0);
  ModifiedSoma(o).evolve(f, s);
  REQUIRE(worst < 1e-12);
}

TEST_CASE("the 10-D sphere function reaches 1e-6 within 100000 evaluations", "[soma]") {
  const FunctionObjective sphere([](std::span<const double> q) {
    double s = 0.0;
    for (double v : q) s += v * v;
    return s;
  });
  SomaOptions o;
  o.max_evaluations = 100000;
  o.generations = 100000;
  o.target_value = 1e-6;
  const SomaResult r = ModifiedSoma(o).evolve(sphere, box(10, -5, 5));
  REQUIRE(r.best_value < 1e-6);
  REQUIRE(r.evaluations <= 100000);
  REQUIRE(r.stop == SomaStop::kTargetReached);
}

TEST_CASE("stopping rules: budget stall and the progress callback", "[soma]") {
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(4, -5.12, 5.12);
  SomaOptions o;
  o.generations = 1000;
  o.max_evaluations = 32 + 5 * 32 * 36;
  SomaResult r = ModifiedSoma(o).evolve(f, s);
  REQUIRE(r.stop == SomaStop::kEvaluationBudget);
  REQUIRE(r.evaluations == o.max_evaluations);
  o.max_evaluations = 0;
  o.stall_generations = 3;
  const FunctionObjective flat([](std::span<const double>) { return 1.0; });
  r = ModifiedSoma(o).evolve(flat, s);
  REQUIRE(r.stop == SomaStop::kStalled);
  REQUIRE(r.log.back().generation == 3);
  o.stall_generations = 0;
  int seen = 0;
  r = ModifiedSoma(o).evolve(f, s, [&](const GenerationRecord& rec, const Eigen::VectorXd& best) {
    ++seen;
    REQUIRE(best.size() == 4);
    REQUIRE(rec.best <= rec.median);
    return rec.generation < 4;
  });
  REQUIRE(r.stop == SomaStop::kInterrupted);
  REQUIRE(seen == 5);
  REQUIRE(r.log.back().generation == 4);
  // The log's best never gets worse.
  for (std::size_t g = 1; g < r.log.size(); ++g) REQUIRE(r.log[g].best <= r.log[g - 1].best);
}

TEST_CASE("beta = 0 (classical SOMA) runs and differs from the modified SOMA", "[soma]") {
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(5, -5.12, 5.12);
  SomaOptions o;
  o.generations = 10;
  const SomaResult modified = ModifiedSoma(o).evolve(f, s);
  o.beta = 0.0;
  const SomaResult classical = ModifiedSoma(o).evolve(f, s);
  REQUIRE(classical.best != modified.best);
  REQUIRE(std::isfinite(classical.best_value));
}

TEST_CASE("minimum-time double integrator solved through the indirect evaluator", "[soma][indirect]") {
  Problem p = double_integrator_problem(-1.0, 0.0);
  p.integrator.kind = IntegratorKind::kRk4;
  p.integrator.rk4_dt = 0.005;
  p.integrator.stop_check_dt = 0.005;
  const IndirectEvaluator ev(p);
  const EvaluatorObjective obj(ev);
  SomaOptions o;
  o.population = 16;
  o.generations = 25;
  o.threads = 2;
  // The statistical claim (9 of 10) is checked in the normal build; under the sanitizers, which run
  // ten times slower, three seeds still exercise every code path.
  int good = 0;
  const int seeds = test::sanitized() ? 3 : 10;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.seed = seed;
    const SomaResult r = ModifiedSoma(o).evolve(obj, ev.search_space());
    auto s = ev.make_scratch();
    const Evaluation e = ev.evaluate({r.best.data(), static_cast<std::size_t>(r.best.size())}, *s);
    if (e.status == EvaluationStatus::kEarlyStop && std::abs(e.t_f - 2.0) <= 0.02) ++good;
  }
  REQUIRE(good >= (test::sanitized() ? 2 : 9));
}

TEST_CASE("restarts redraw a collapsed population and stay reproducible", "[soma]") {
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(4, -5.12, 5.12);
  SomaOptions o;
  o.generations = 60;
  o.restart_generations = 5;
  o.threads = 1;
  const SomaResult a = ModifiedSoma(o).evolve(f, s);
  o.threads = 2;
  const SomaResult b = ModifiedSoma(o).evolve(f, s);
  REQUIRE(a.restarts > 0);
  REQUIRE(a.best == b.best);
  REQUIRE(a.restarts == b.restarts);
  // Each restart evaluates the H − 1 new individuals on top of the walks.
  REQUIRE(a.evaluations == 32 + 60LL * 32 * 36 + a.restarts * 31LL);
  // The best is kept through restarts: the logged best never gets worse.
  for (std::size_t g = 1; g < a.log.size(); ++g) REQUIRE(a.log[g].best <= a.log[g - 1].best);
  // Off by default: the paper's algorithm.
  REQUIRE(SomaOptions{}.restart_generations == 0);
}

TEST_CASE("initial vectors seed the population for a warm start", "[soma]") {
  const FunctionObjective sphere([](std::span<const double> q) {
    double s = 0.0;
    for (double v : q) s += (v - 0.5) * (v - 0.5);
    return s;
  });
  const SearchSpace s = box(6, -5, 5);
  SomaOptions o;
  o.generations = 0;  // only the initial population
  const Eigen::VectorXd good = Eigen::VectorXd::Constant(6, 0.5), outside = Eigen::VectorXd::Constant(6, 9.0);
  const SomaResult r = ModifiedSoma(o).evolve(sphere, s, {}, {outside, good});
  REQUIRE(r.best_value == 0.0);
  REQUIRE(r.best == good);
  REQUIRE(r.evaluations == 32);
  // Too many, or of the wrong size, are refused.
  REQUIRE_THROWS_WITH(ModifiedSoma(o).evolve(sphere, s, {}, std::vector<Eigen::VectorXd>(33, good)),
                      Catch::Contains("more initial vectors"));
  REQUIRE_THROWS_WITH(ModifiedSoma(o).evolve(sphere, s, {}, {Eigen::VectorXd::Zero(3)}), Catch::Contains("components"));
}
