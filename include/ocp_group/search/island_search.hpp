#pragma once
// How solve() (solve.hpp) runs as one island of several: its search migrates through migration(),
// then gather() brings every island's result to island 0, which refines and reports: alone, or with
// the refinement's solves spread over every island (refinement_tasks()).
#include <string>
#include <vector>

#include "ocp_group/search/island_report.hpp"
#include "ocp_group/optimizer/migration.hpp"
#include "ocp_group/optimizer/modified_soma.hpp"
#include "ocp_group/search/route_class.hpp"
#include "ocp_group/support/task_runner.hpp"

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
  // The runner of the refinement's solves when they spread over the islands; null when island 0
  // refines alone. With one, every island refines: after gather() each calls share() for island
  // 0's starts and runs the refinement alike through it; island 0 alone goes on from its report.
  virtual TaskRunner* refinement_tasks() = 0;
  // Island 0's `bytes` on every island (every island calls it; the others' argument is ignored).
  virtual std::string share(const std::string& bytes) = 0;
};

}  // namespace ocp_group
