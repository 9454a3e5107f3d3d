#pragma once
// The island model over MPI: one modified SOMA population per rank of MPI_COMM_WORLD, migrating
// on the schedule of IslandSettings (ring: MPI_Sendrecv to the next rank; all: MPI_Allgather), the
// ranks agreeing after every generation on whether to stop (MPI_Allgather of one int), and the
// islands' results reduced to rank 0 at the end; the refinement after it, with `spread_refinement`,
// has its solves spread over the ranks (mpi_tasks.hpp). Built only when OCP_GROUP_MPI is on.
//
// A test injects faults through `faults` (island_faults.hpp): a rank that leaves after a generation
// as a crashed one would, a refinement task that throws.
#include <string>

#include "ocp_group/search/island_faults.hpp"
#include "ocp_group/search/island_search.hpp"
#include "ocp_group/optimizer/island_settings.hpp"
#include "ocp_group/search/mpi_session.hpp"
#include "ocp_group/search/mpi_tasks.hpp"

namespace ocp_group::mpi {

class MpiIslands final : public IslandSearch, private Migration {
 public:
  // `dimension`: the search space's, the same on every rank.
  MpiIslands(const Session& session, const IslandSettings& settings, int dimension, bool spread_refinement,
             const IslandFaults& faults = {});
  Migration& migration() override { return *this; }
  bool gather(SomaResult& search, std::vector<RouteArchive::Entry>& candidates, IslandReport& report) override;
  TaskRunner* refinement_tasks() override { return spread_refinement_ ? &tasks_ : nullptr; }
  std::string share(const std::string& bytes) override { return broadcast_bytes(bytes); }

 private:
  int island() const override { return session_.rank(); }
  std::optional<SomaStop> after_generation(int generation, std::optional<SomaStop> own,
                                           IslandPopulation population) override;
  void migrate(IslandPopulation& population, int generation);

  const Session& session_;
  IslandSettings settings_;
  int dimension_;
  bool spread_refinement_;
  MpiTaskRunner tasks_;
  std::function<void(int rank, int ranks, int generation)> after_generation_;  // a test's fault, or empty
  int migrations_ = 0;
  long long bytes_per_migration_ = 0;
  double communication_seconds_ = 0.0;
};

}  // namespace ocp_group::mpi
