#pragma once
// What an island search did (summary.yaml's `islands:` block): the ranks, the schedule, each
// island's best and work, and what the migrations cost.
#include <vector>

#include "ocp_group/optimizer/island_settings.hpp"

namespace ocp_group {

struct IslandReport {
  bool ran = false;        // the search ran as islands over MPI ranks
  int islands = 1;         // the rank count
  IslandSettings settings; // the schedule
  int best_island = 0;     // whose best the result is
  std::vector<double> best_values;         // each island's best search value, island 0 first
  std::vector<long long> evaluations;      // each island's evaluations
  int migrations = 0;                      // exchanges of individuals
  long long bytes_per_migration = 0;       // sent by one island in one migration
  double communication_seconds = 0.0;      // island 0's time in agreement, migration and reduction
  double search_seconds = 0.0;             // island 0's search, communication included
};

}  // namespace ocp_group
