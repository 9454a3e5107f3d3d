#include "ocp_group/search/mpi_tasks.hpp"

#include <exception>
#include <utility>

namespace ocp_group::mpi {

namespace {

// One task on this rank, after a test's fault (if any): an exception is a failed result (every rank
// learns it), not an end of the job, as a failed child is in the process pool.
ProcessTaskResult run_one(const Task& task, int t, int rank, const std::function<void(int, int)>& before_task) {
  ProcessTaskResult r;
  try {
    if (before_task) before_task(t, rank);
    r.bytes = task(t, false);
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = e.what();
  } catch (...) {
    r.error = "the task threw a non-standard exception";
  }
  return r;
}

}  // namespace

MpiTaskRunner::MpiTaskRunner(const Session& session, std::function<void(int task, int rank)> before_task)
    : session_(session), before_task_(std::move(before_task)) {}

std::vector<ProcessTaskResult> MpiTaskRunner::run(int count, const Task& task, const std::function<bool()>& stop,
                                                  const TaskDone& done) {
  const int P = session_.size(), me = session_.rank();
  ByteWriter mine;  // this rank's results: task number, whether it ran, ok, bytes, error
  for (int t = me; t < count; t += P) {
    ProcessTaskResult r;
    const bool ran = !(stop && stop());
    if (ran)
      r = run_one(task, t, me, before_task_);
    else
      r.error = "not run: stopped";  // as the process pool says it
    mine.put<int>(t).put<bool>(ran).put<bool>(r.ok).put_string(r.bytes).put_string(r.error);
  }
  std::vector<ProcessTaskResult> results(static_cast<std::size_t>(count));
  std::vector<bool> ran(static_cast<std::size_t>(count));
  const std::vector<std::string> all = allgather_bytes(mine.bytes());
  for (int from = 0; from < P; ++from) {
    ByteReader in(all[from]);
    for (int t = from; t < count; t += P) {
      if (in.get<int>() != t) throw MpiError("rank " + std::to_string(from) + " sent the results of other tasks");
      ProcessTaskResult& r = results[t];
      ran[t] = in.get<bool>();
      r.ok = in.get<bool>();
      r.bytes = in.get_string();
      r.error = in.get_string();
    }
  }
  // In order of task on every rank, so that the progress lines (rank 0's) follow the batch; a task
  // that was not run is not reported, as in the process pool.
  if (done)
    for (int t = 0; t < count; ++t)
      if (ran[t]) done(t, results[t]);
  return results;
}

}  // namespace ocp_group::mpi
