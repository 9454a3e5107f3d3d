#include "ocp_group/optimizer/migration.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "ocp_group/optimizer/island_settings.hpp"

namespace ocp_group {

bool IslandSettings::IsValid(std::string* why) const {
  std::ostringstream err;
  if (migration_interval < 1)
    err << "migration_interval must be >= 1 (generations between migrations), got " << migration_interval << "; ";
  if (migrants < 1) err << "migrants must be >= 1, got " << migrants << "; ";
  if (topology != IslandTopology::kRing && topology != IslandTopology::kAll)
    err << "topology must be ring or all; ";
  const std::string s = err.str();
  if (why) *why = s.empty() ? "" : s.substr(0, s.size() - 2);
  return s.empty();
}

std::vector<int> incoming_islands(IslandTopology topology, int island, int islands) {
  std::vector<int> from;
  if (islands < 2) return from;
  if (topology == IslandTopology::kRing) return {(island + islands - 1) % islands};
  for (int i = 0; i < islands; ++i)
    if (i != island) from.push_back(i);
  return from;
}

namespace {
// Indices of the population ordered by value, best first; ties by index, so the order is fixed.
std::vector<int> ranked(const std::vector<double>& values) {
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  return order;
}
}  // namespace

std::vector<Migrant> best_migrants(const IslandPopulation& population, int count) {
  const std::vector<int> order = ranked(population.values);
  std::vector<Migrant> out;
  for (int i = 0; i < count && i < static_cast<int>(order.size()); ++i) {
    const int j = order[i];
    out.push_back({population.values[j], population.individuals[j], population.historical[j]});
  }
  return out;
}

int admit_migrants(IslandPopulation& population, const std::vector<Migrant>& arrivals, int count) {
  std::vector<int> best(arrivals.size());
  std::iota(best.begin(), best.end(), 0);
  std::stable_sort(best.begin(), best.end(), [&](int a, int b) { return arrivals[a].value < arrivals[b].value; });
  std::vector<int> worst = ranked(population.values);
  std::reverse(worst.begin(), worst.end());  // worst first; among equals the higher index first
  int taken = 0;
  for (int i = 0; i < count && i < static_cast<int>(best.size()) && i < static_cast<int>(worst.size()); ++i) {
    const Migrant& m = arrivals[best[i]];
    const int j = worst[i];
    if (!(m.value < population.values[j])) break;  // the rest of the arrivals are no better
    population.individuals[j] = m.q;
    population.historical[j] = m.historical;
    population.values[j] = m.value;
    ++taken;
  }
  return taken;
}

}  // namespace ocp_group
