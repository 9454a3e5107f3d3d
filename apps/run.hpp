#pragma once
// One run of the command: an --evaluate of a given vector, or one search (with its later stages)
// of a series, rendered for rank 0 to write.
#include <filesystem>
#include <string>

#include "command_line.hpp"
#include "ocp_group/output/output.hpp"
#include "ocp_group/output/output_directory.hpp"
#include "ocp_group/search/island_faults.hpp"
#include "ranks.hpp"
#include "settings.hpp"

namespace ocp_group::app {

// What every run of the command shares once its input is checked and its output directory made.
struct Work {
  const Ranks& ranks;
  const CommandLine& line;
  const Settings& settings;
  OutputDirectory* output;              // rank 0's; null on the others
  std::filesystem::path staging;        // rank 0's staging directory; empty on the others
  std::string command_line;             // as summary.yaml records it
  const IslandFaults& faults;           // a test's faults for the MPI island model, or none
};

// One run of a series as its rank made it, for rank 0 to write (sent there under --mpi runs).
struct RenderedRun {
  int index = 0;  // 0-based run number
  RunFiles files;
  SeriesRow row;
  std::string report, warning;
  bool interrupted = false;
  std::string stage;  // the stage that was cut, when interrupted
};

// "run-NN" for run `index` (0-based) of a series of `runs`, "" for a single run.
std::string run_name(int runs, int index);

// --evaluate on rank 0: the given vector evaluated, written, published, reported. Returns the exit code.
int evaluate_given(const Work& work);

// Run `r` of the series (seed: the file's + r), with its progress on stderr; under `islands`
// (not --mpi runs) every rank searches it as one island. False on a rank whose island is not 0:
// island 0 refines, reports and writes.
bool run_one(const Work& work, int r, bool islands, int generations_planned, RenderedRun& out);

// Rank 0 writes a rendered run into its directory of the staging directory and prints its report
// (and warning); its files are dropped.
void write_rendered(const Work& work, RenderedRun& run);

}  // namespace ocp_group::app
