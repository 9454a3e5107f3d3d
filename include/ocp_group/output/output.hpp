#pragma once
// Files a run writes (README "Outputs"): trajectory.csv, log.csv, summary.yaml, and series.yaml for
// a series. Every file is written whole or not at all: to a temporary name, then renamed.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ocp_group/problem/problem.hpp"
#include "ocp_group/solve.hpp"

namespace ocp_group {

struct RunInfo {
  std::uint64_t seed = 0;
  int threads = 1;
  std::string command_line;
  std::string signal;  // a signal the run received and what it did, e.g. "SIGTERM stopped the search"; empty: none
};

// Throws std::runtime_error naming the file and the system's reason (e.g. "No space left on device").
void write_file_atomically(const std::filesystem::path& path, const std::string& content);
// Writes all of content to fd, retrying short writes; false with errno set on failure.
bool write_all(int fd, std::string_view content);

// The problem in the problem-file format (docs/problem-format.md); load_problem reads it back.
std::string problem_yaml(const Problem& problem);
// trajectory.csv as a table, one row per output time: t, the solution's trajectory columns (states,
// controls, and for PMP costates, switching functions and H_eps), each robot's delta, distance to the
// nearest obstacle edge and to the nearest other robot. The one source of the CSV file and of the
// Python module's arrays.
struct TrajectoryTable {
  std::vector<std::string> columns;
  // Per column: time, state, control, costate, switching, hamiltonian, delta, clearance (or other).
  std::vector<std::string> kinds;
  std::vector<std::vector<double>> rows;
};
TrajectoryTable trajectory_table(const Problem& problem, const Solution& solution);
std::string trajectory_csv(const Problem& problem, const Solution& solution);
std::string log_csv(const SomaResult& search);
std::string summary_yaml(const Problem& problem, const Solution& solution, const RunInfo& info);
// Writes trajectory.csv, log.csv (searches only) and summary.yaml into dir (created if needed).
void write_run(const std::filesystem::path& dir, const Problem& problem, const Solution& solution, const RunInfo& info);

// The texts of a run's files, made where the run ran and written where the output is (a series
// spread over MPI ranks: every rank renders, rank 0 writes).
struct RunFiles {
  bool searched = true;  // false: no log.csv
  std::string trajectory, log, summary;
};
RunFiles render_run(const Problem& problem, const Solution& solution, const RunInfo& info);
void write_run_files(const std::filesystem::path& dir, const RunFiles& files);

struct SeriesEntry {
  std::string directory;
  std::uint64_t seed = 0;
  Solution solution;
};
// What series.yaml says of one run.
struct SeriesRow {
  std::string directory;
  std::uint64_t seed = 0;
  std::string status;
  double J = 0.0, t_f = 0.0, verified_J = 0.0, wall_seconds = 0.0;
};
SeriesRow series_row(const SeriesEntry& entry);
std::string series_yaml(Method method, const std::vector<SeriesEntry>& runs);
std::string series_yaml(Method method, const std::vector<SeriesRow>& runs);

}  // namespace ocp_group
