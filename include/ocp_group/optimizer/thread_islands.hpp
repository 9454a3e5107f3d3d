#pragma once
// Several islands in one process: each population evolved on a thread of its own, the islands
// exchanging through shared memory with the same agreement and schedule as the MPI ranks of
// mpi_islands.hpp, so a run here gives what the same islands give over MPI. For tests of the
// island model without MPI, and for islands on one machine.
#include <vector>

#include "ocp_group/optimizer/island_settings.hpp"
#include "ocp_group/optimizer/modified_soma.hpp"

namespace ocp_group {

// The result of every island, island 0 first. Each island uses soma.options().threads threads.
// An exception on one island stops the others at their next generation and is rethrown here.
std::vector<SomaResult> evolve_islands(const ModifiedSoma& soma, const Objective& objective, const SearchSpace& space,
                                       int islands, const IslandSettings& settings);

}  // namespace ocp_group
