#pragma once
// The hook through which an island model joins several populations of the modified SOMA
// (modified_soma.hpp). The SOMA calls it on its calling thread after every generation; the islands
// agree there on whether to stop (so that none waits for one that has stopped) and, on the
// schedule's generations, exchange individuals.
#include <Eigen/Dense>
#include <optional>
#include <vector>

namespace ocp_group {

enum class SomaStop;  // modified_soma.hpp

// A population as the SOMA holds it, for the hook to read and to change.
struct IslandPopulation {
  std::vector<Eigen::VectorXd>& individuals;
  std::vector<double>& values;
  std::vector<Eigen::VectorXd>& historical;  // the historical vectors of (25)
};

class Migration {
 public:
  virtual ~Migration() = default;
  // Which island this population is. Its random streams derive from (seed, island, generation,
  // individual); island 0's are exactly those of a population without islands.
  virtual int island() const = 0;
  // After generation `generation` (0: the initial population): `own` is why this island would stop
  // now (nullopt: it would go on). Returns the same answer on every island: nullopt when no island
  // stops, else the stop of the lowest-numbered island that does. When all go on, the population
  // may have been changed by the arrivals of a migration.
  virtual std::optional<SomaStop> after_generation(int generation, std::optional<SomaStop> own,
                                                   IslandPopulation population) = 0;
};

// One individual on its way to another island.
struct Migrant {
  double value = 0.0;
  Eigen::VectorXd q;
  Eigen::VectorXd historical;
};

// The `count` best individuals, best first (ties: the lower index first).
std::vector<Migrant> best_migrants(const IslandPopulation& population, int count);
// The `count` best arrivals (ties: the earlier in `arrivals` first) replace the worst individuals,
// the best arrival the worst individual and so on, each only if it is better than what it replaces.
// Returns how many were taken.
int admit_migrants(IslandPopulation& population, const std::vector<Migrant>& arrivals, int count);

}  // namespace ocp_group
