#pragma once
// Where a stage's independent tasks run: the refinement's NLP solves take a TaskRunner, so that the
// same stage runs them in forked worker processes (ProcessTaskRunner, the default) or spread over
// the ranks of an MPI job (search/mpi_tasks.hpp), whose ranks all run the stage alike.
#include <functional>
#include <string>
#include <vector>

#include "ocp_group/support/process_pool.hpp"

namespace ocp_group {

using Task = std::function<std::string(int task, bool forked)>;
using TaskDone = std::function<void(int task, const ProcessTaskResult&)>;

class TaskRunner {
 public:
  virtual ~TaskRunner() = default;
  // Runs task(i, forked) for i in [0, count) with run_tasks' contract (process_pool.hpp): results
  // in order of i, each also reported to `done`; when `stop` returns true no further task starts;
  // a task that throws gives ok = false. Every caller of one runner gets the same results.
  virtual std::vector<ProcessTaskResult> run(int count, const Task& task, const std::function<bool()>& stop,
                                             const TaskDone& done) = 0;
  // Whether to stop, as every caller of this runner decides it: `local` is this caller's own wish.
  // A caller that takes its decisions from it takes the same ones as the others.
  virtual bool agree_stop(bool local) = 0;
  // The lead caller's `mine` for every caller: decisions taken from what a caller computed on its
  // own (not from run()'s results) are taken from the lead's.
  virtual std::string lead(const std::string& mine) = 0;
  virtual int workers() const = 0;  // tasks that run at once
  virtual int ranks() const = 0;    // MPI ranks the tasks spread over (1: this process alone)
};

// The tasks in at most `processes` forked worker processes (processes ≤ 1: on the calling thread).
// A single task runs on the calling thread too: a child has none of the caller's threads, so a
// lone solve in a child would leave all but one core idle (the transcription's worker pool runs
// its intervals on every thread; same result bit for bit).
class ProcessTaskRunner final : public TaskRunner {
 public:
  explicit ProcessTaskRunner(int processes);
  std::vector<ProcessTaskResult> run(int count, const Task& task, const std::function<bool()>& stop,
                                     const TaskDone& done) override;
  bool agree_stop(bool local) override { return local; }  // the only caller decides alone
  std::string lead(const std::string& mine) override { return mine; }
  int workers() const override { return processes_; }
  int ranks() const override { return 1; }

 private:
  int processes_;
};

}  // namespace ocp_group
