#pragma once
// The command's series of runs (--runs, seeds S, S+1, ...): on one process; under mpirun --mpi
// islands, every run one island model over the ranks; under --mpi runs, every rank its own share of
// the runs, sent to rank 0 to be written with its own.
#include "run.hpp"

namespace ocp_group::app {

// Runs the series, rank 0 writing every run, series.yaml (for more than one run) and publishing
// the output directory. Returns the exit code (after finish()).
int run_series(const Work& work);

}  // namespace ocp_group::app
