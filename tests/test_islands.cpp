// The island model without MPI: the migration hook of the SOMA, the in-process islands that are its
// test double, and the rules the MPI ranks share with them (streams, schedule, stop agreement).
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "ocp_group/optimizer/island_settings.hpp"
#include "ocp_group/optimizer/migration.hpp"
#include "ocp_group/optimizer/thread_islands.hpp"

using namespace ocp_group;

namespace {

SearchSpace box(int d, double lo, double hi) {
  SearchSpace s;
  s.lower = Eigen::VectorXd::Constant(d, lo);
  s.upper = Eigen::VectorXd::Constant(d, hi);
  return s;
}

double rastrigin(std::span<const double> q) {
  double s = 10.0 * q.size();
  for (double v : q) s += v * v - 10.0 * std::cos(2 * M_PI * v);
  return s;
}

SomaOptions small_options() {
  SomaOptions o;
  o.population = 12;
  o.generations = 20;
  o.seed = 11;
  o.threads = 1;
  return o;
}

void require_same(const SomaResult& a, const SomaResult& b) {
  REQUIRE(a.best == b.best);
  REQUIRE(a.best_value == b.best_value);
  REQUIRE(a.evaluations == b.evaluations);
  REQUIRE(a.stop == b.stop);
  REQUIRE(a.log.size() == b.log.size());
  for (std::size_t g = 0; g < a.log.size(); ++g) {
    REQUIRE(a.log[g].best == b.log[g].best);
    REQUIRE(a.log[g].median == b.log[g].median);
  }
}

}  // namespace

TEST_CASE("one island gives exactly the result of a population without islands", "[islands]") {
  SomaOptions o = small_options();
  o.restart_generations = 4;  // restarts draw from the island's streams too
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(5, -5.12, 5.12);
  const ModifiedSoma soma(o);
  const SomaResult alone = soma.evolve(f, s);
  IslandSettings settings;
  settings.migration_interval = 1;
  const std::vector<SomaResult> one = evolve_islands(soma, f, s, 1, settings);
  REQUIRE(one.size() == 1);
  require_same(one[0], alone);
}

TEST_CASE("islands are reproducible for any thread count and differ from one another", "[islands]") {
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(5, -5.12, 5.12);
  for (IslandTopology topology : {IslandTopology::kRing, IslandTopology::kAll}) {
    IslandSettings settings;
    settings.migration_interval = 3;
    settings.migrants = 2;
    settings.topology = topology;
    SomaOptions o = small_options();
    const std::vector<SomaResult> a = evolve_islands(ModifiedSoma(o), f, s, 3, settings);
    const std::vector<SomaResult> b = evolve_islands(ModifiedSoma(o), f, s, 3, settings);
    o.threads = 3;
    const std::vector<SomaResult> c = evolve_islands(ModifiedSoma(o), f, s, 3, settings);
    for (int i = 0; i < 3; ++i) {
      require_same(a[i], b[i]);
      require_same(a[i], c[i]);
    }
    // Each island draws from streams of its own.
    REQUIRE(a[0].log[0].best != a[1].log[0].best);
    REQUIRE(a[1].log[0].best != a[2].log[0].best);
  }
}

TEST_CASE("a migration carries the best of the neighbours into the next generation", "[islands]") {
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(5, -5.12, 5.12);
  const int P = 4;
  for (IslandTopology topology : {IslandTopology::kRing, IslandTopology::kAll}) {
    IslandSettings settings;
    settings.migration_interval = 2;
    settings.topology = topology;
    const std::vector<SomaResult> r = evolve_islands(ModifiedSoma(small_options()), f, s, P, settings);
    int improved_by_arrivals = 0;
    for (int g = 2; g + 1 <= 20; g += 2)
      for (int i = 0; i < P; ++i) {
        // A walk never loses its start, so after the migration of generation g an island is at
        // least as good as the best of its sources at g.
        double best_in_reach = r[i].log[g].best;
        for (int from : incoming_islands(topology, i, P)) best_in_reach = std::min(best_in_reach, r[from].log[g].best);
        REQUIRE(r[i].log[g + 1].best <= best_in_reach);
        if (best_in_reach < r[i].log[g].best) ++improved_by_arrivals;
      }
    REQUIRE(improved_by_arrivals > 0);  // the test would not notice a migration that does nothing
    // Without migrations (an interval beyond the run) the islands are independent and end elsewhere.
    settings.migration_interval = 1000;
    const std::vector<SomaResult> apart = evolve_islands(ModifiedSoma(small_options()), f, s, P, settings);
    bool differs = false;
    for (int i = 0; i < P; ++i) differs = differs || apart[i].best_value != r[i].best_value;
    REQUIRE(differs);
  }
}

TEST_CASE("the islands stop together at the first island's reason", "[islands]") {
  const FunctionObjective f(rastrigin);
  const SearchSpace s = box(5, -5.12, 5.12);
  SomaOptions o = small_options();
  o.generations = 200;
  IslandSettings settings;
  settings.migration_interval = 1000;  // independent islands: they reach the target at different times
  // The target: the median over the islands' best at generation 20 of a run without target.
  const std::vector<SomaResult> free = evolve_islands(ModifiedSoma(o), f, s, 3, settings);
  std::vector<double> at20{free[0].log[20].best, free[1].log[20].best, free[2].log[20].best};
  std::sort(at20.begin(), at20.end());
  o.target_value = at20[1];
  const std::vector<SomaResult> r = evolve_islands(ModifiedSoma(o), f, s, 3, settings);
  int first = 1000;
  for (const SomaResult& x : free)
    for (const GenerationRecord& rec : x.log)
      if (rec.best <= o.target_value) {
        first = std::min(first, rec.generation);
        break;
      }
  REQUIRE(first <= 20);
  for (const SomaResult& x : r) {
    REQUIRE(x.log.back().generation == first);
    REQUIRE(x.stop == SomaStop::kTargetReached);
  }
  // With a budget and restarts the islands count different evaluations; still they stop together.
  o.target_value = -std::numeric_limits<double>::infinity();
  o.restart_generations = 2;
  o.max_evaluations = 5000;
  const std::vector<SomaResult> b = evolve_islands(ModifiedSoma(o), f, s, 3, settings);
  for (const SomaResult& x : b) {
    REQUIRE(x.log.size() == b[0].log.size());
    REQUIRE(x.evaluations <= 5000);
  }
}

TEST_CASE("an island that fails stops the others and its error reaches the caller", "[islands]") {
  std::atomic<int> calls{0};
  const FunctionObjective f([&](std::span<const double> q) {
    if (++calls == 500) throw std::runtime_error("integration blew up");
    return rastrigin(q);
  });
  SomaOptions o = small_options();
  o.generations = 100000;  // the others would run for long if not stopped
  IslandSettings settings;
  REQUIRE_THROWS_WITH(evolve_islands(ModifiedSoma(o), f, box(5, -5.12, 5.12), 3, settings), "integration blew up");
  REQUIRE(calls < 20000);
}

TEST_CASE("migrants: the best leave, the worst are replaced only by better arrivals", "[islands]") {
  std::vector<Eigen::VectorXd> q{Eigen::VectorXd::Constant(2, 0.0), Eigen::VectorXd::Constant(2, 1.0),
                                 Eigen::VectorXd::Constant(2, 2.0), Eigen::VectorXd::Constant(2, 3.0)};
  std::vector<Eigen::VectorXd> h{Eigen::VectorXd::Constant(2, 10.0), Eigen::VectorXd::Constant(2, 11.0),
                                 Eigen::VectorXd::Constant(2, 12.0), Eigen::VectorXd::Constant(2, 13.0)};
  std::vector<double> f{5.0, 1.0, 9.0, 1.0};
  IslandPopulation pop{q, f, h};
  const std::vector<Migrant> out = best_migrants(pop, 3);
  REQUIRE(out.size() == 3);
  REQUIRE(out[0].value == 1.0);
  REQUIRE(out[0].q == q[1]);  // equal values: the lower index first
  REQUIRE(out[0].historical == h[1]);
  REQUIRE(out[1].q == q[3]);
  REQUIRE(out[2].value == 5.0);
  const std::vector<Migrant> arrivals{{6.0, Eigen::VectorXd::Constant(2, 7.0), Eigen::VectorXd::Constant(2, 17.0)},
                                      {0.5, Eigen::VectorXd::Constant(2, 8.0), Eigen::VectorXd::Constant(2, 18.0)},
                                      {4.0, Eigen::VectorXd::Constant(2, 9.0), Eigen::VectorXd::Constant(2, 19.0)}};
  // The best arrival (0.5) replaces the worst (9), the next (4) the next worst (5); 6 beats nothing left.
  REQUIRE(admit_migrants(pop, arrivals, 3) == 2);
  REQUIRE(f == std::vector<double>{4.0, 1.0, 0.5, 1.0});
  REQUIRE(q[2] == Eigen::VectorXd::Constant(2, 8.0));
  REQUIRE(h[2] == Eigen::VectorXd::Constant(2, 18.0));
  REQUIRE(h[0] == Eigen::VectorXd::Constant(2, 19.0));
  // Now the worst is 4: only the best arrival (0.5) beats it.
  REQUIRE(admit_migrants(pop, arrivals, 3) == 1);
  REQUIRE(f == std::vector<double>{0.5, 1.0, 0.5, 1.0});
}
