#pragma once
// How solve() (solve.hpp) runs as one island of several: its search migrates through migration(),
// then gather() brings every island's result to island 0, which alone refines and reports.
#include <vector>

#include "ocp_group/search/island_report.hpp"
#include "ocp_group/optimizer/migration.hpp"
#include "ocp_group/optimizer/modified_soma.hpp"
#include "ocp_group/search/route_class.hpp"

namespace ocp_group {

class IslandSearch {
 public:
  virtual ~IslandSearch() = default;
  virtual Migration& migration() = 0;
  // Every island calls it after its search with its result and its best refinement candidates.
  // Island 0 gets back, in `search`, the result of the island with the best value (the lowest
  // island among equals) with the evaluations of all islands; in `candidates`, those of every
  // island; and the report; it returns true. The other islands return false: their part is done.
  virtual bool gather(SomaResult& search, std::vector<RouteArchive::Entry>& candidates, IslandReport& report) = 0;
};

}  // namespace ocp_group
