#include "series.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "signals.hpp"

namespace ocp_group::app {

namespace {

#if OCP_GROUP_WITH_MPI
std::string pack(const std::vector<RenderedRun>& runs) {
  mpi::ByteWriter w;
  w.put<std::int64_t>(static_cast<std::int64_t>(runs.size()));
  for (const RenderedRun& r : runs) {
    w.put<int>(r.index).put<bool>(r.files.searched).put_string(r.files.trajectory).put_string(r.files.log);
    w.put_string(r.files.summary).put_string(r.row.directory).put<std::uint64_t>(r.row.seed).put_string(r.row.status);
    w.put<double>(r.row.J).put<double>(r.row.t_f).put<double>(r.row.verified_J).put<double>(r.row.wall_seconds);
    w.put_string(r.report).put_string(r.warning).put<bool>(r.interrupted).put_string(r.stage);
  }
  return w.bytes();
}

std::vector<RenderedRun> unpack(const std::string& bytes) {
  mpi::ByteReader in(bytes);
  std::vector<RenderedRun> runs(static_cast<std::size_t>(in.get<std::int64_t>()));
  for (RenderedRun& r : runs) {
    r.index = in.get<int>();
    r.files.searched = in.get<bool>();
    r.files.trajectory = in.get_string();
    r.files.log = in.get_string();
    r.files.summary = in.get_string();
    r.row.directory = in.get_string();
    r.row.seed = in.get<std::uint64_t>();
    r.row.status = in.get_string();
    r.row.J = in.get<double>();
    r.row.t_f = in.get<double>();
    r.row.verified_J = in.get<double>();
    r.row.wall_seconds = in.get<double>();
    r.report = in.get_string();
    r.warning = in.get_string();
    r.interrupted = in.get<bool>();
    r.stage = in.get_string();
  }
  return runs;
}
#endif

// A spread series (--mpi runs): every rank's runs to rank 0, which writes them with its own, in
// order of run.
void gather_spread_runs(const Work& work, std::vector<RenderedRun>& done) {
#if OCP_GROUP_WITH_MPI
  if (!work.ranks.root()) {
    mpi::send_bytes(pack(done), 0, 3);
    done.clear();
    return;
  }
  for (int from = 1; from < work.ranks.size; ++from)
    for (RenderedRun& r : unpack(mpi::receive_bytes(from, 3))) {
      write_rendered(work, r);
      done.push_back(std::move(r));
    }
  std::sort(done.begin(), done.end(), [](const RenderedRun& a, const RenderedRun& b) { return a.index < b.index; });
#else
  (void)work, (void)done;
#endif
}

// The generations that will run: with refinement the search stops at refine.search_generations.
int planned_generations(const Problem& problem, Method method) {
  int planned = method == Method::kPmp ? problem.pmp.generations : problem.direct.generations;
  if (problem.refine.enabled && problem.refine.search_generations > 0)
    planned = std::min(planned, problem.refine.search_generations);
  return planned;
}

// Islands start every run together: whether a signal ends the series is agreed by all, or one
// rank would wait in the next run's first generation for one that has stopped.
bool series_stopped(const Work& work, bool spread) {
#if OCP_GROUP_WITH_MPI
  if (work.ranks.session && !spread) return work.ranks.session->maximum(caught_signal()) != 0;
#else
  (void)work, (void)spread;
#endif
  return caught_signal() != 0;
}

}  // namespace

int run_series(const Work& work) {
  const Ranks& ranks = work.ranks;
  const int runs = work.line.runs;
  // Which runs this rank does: all of them, or under `--mpi runs` every ranks-th from its own rank.
  const bool spread = ranks.size > 1 && work.line.mpi_split == "runs";
  const int generations_planned = planned_generations(work.settings.problem, work.settings.method);
  std::vector<RenderedRun> done;
  for (int r = spread ? ranks.rank : 0; r < runs && !series_stopped(work, spread); r += spread ? ranks.size : 1) {
    RenderedRun out;
    if (!run_one(work, r, !spread, generations_planned, out)) continue;
    if (ranks.root()) write_rendered(work, out);  // written now; another rank's runs wait in `done` to be sent
    done.push_back(std::move(out));
  }
  if (spread) gather_spread_runs(work, done);
  if (!ranks.root()) return finish(ranks, exit_code_after_signal());
  std::vector<SeriesRow> series;
  for (const RenderedRun& r : done) series.push_back(r.row);
  if (runs > 1 && !series.empty()) write_file_atomically(work.staging / "series.yaml", series_yaml(work.settings.method, series));
  work.output->publish();
  if (const int signo = caught_signal()) {
    const bool stopped = !done.empty() && done.back().interrupted;
    fmt::print(stderr, "ocp_group: {}; {} written to {}\n",
               signal_info(stopped ? done.back().stage : std::string(), false),
               stopped ? "the best result so far is" : "the results are", work.line.out_dir);
    return finish(ranks, kExitSignalBase + signo);
  }
  return finish(ranks, kExitOk);
}

}  // namespace ocp_group::app
