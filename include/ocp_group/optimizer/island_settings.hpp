#pragma once
// Settings of the island model (the problem file's `islands:` section): every migration_interval
// generations each island sends its best `migrants` individuals to its neighbours and replaces its
// worst with the best arrivals. Used by the MPI islands (mpi_islands.hpp) and by the in-process
// islands (thread_islands.hpp); one island (one MPI rank) never migrates.
#include <string>
#include <vector>

#include "ocp_group/support/enum_names.hpp"

namespace ocp_group {

enum class IslandTopology {
  kRing,  // island i sends to i + 1 and hears from i − 1 (mod the island count)
  kAll,   // every island sends to every other; each takes the best arrivals of all
};
template <>
struct EnumNames<IslandTopology> {
  static constexpr std::array<std::pair<IslandTopology, const char*>, 2> table{
      {{IslandTopology::kRing, "ring"}, {IslandTopology::kAll, "all"}}};
};
inline const char* to_string(IslandTopology topology) { return enum_name(topology); }

struct IslandSettings {
  int migration_interval = 16;  // generations between migrations
  int migrants = 1;             // k: individuals each island sends (and at most replaces); 1 fits any population
  IslandTopology topology = IslandTopology::kRing;

  // True after the generations at which the islands exchange individuals (never generation 0).
  bool migrates_after(int generation) const { return generation > 0 && generation % migration_interval == 0; }
  // False with a message naming every bad value by its key (migrants against the population is
  // checked by Problem::IsValid, which knows both).
  bool IsValid(std::string* why) const;
};

// The islands whose emigrants island `island` of `islands` receives, in a fixed order.
std::vector<int> incoming_islands(IslandTopology topology, int island, int islands);

}  // namespace ocp_group
