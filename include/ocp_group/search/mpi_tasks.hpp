#pragma once
// The refinement's tasks spread over the ranks of MPI_COMM_WORLD (support/task_runner.hpp): every
// rank runs the same stage on the same inputs and calls run() alike; task t runs on rank t % P, on
// that rank's calling thread (forked = false: its thread pools are there), and every task's result
// bytes reach every rank (one allgather per call), so that every rank takes the same decisions
// from them. Which task runs where changes no result, as the number of worker processes does not.
//
// Stops: a rank that is asked to stop starts none of its remaining tasks (they report "not run");
// agree_stop() is an MPI all-reduce of every rank's wish, so a rank that sees a stop never leaves
// the others waiting. The stop request must stay true once it has been (a signal's flag does).
// What a rank computes on its own between run()s (the refinement's replays and hard follow-ups)
// decides through lead(): rank 0's view for all. A task that throws is a failed result on every
// rank (its message as the error), as a failed child is in the process pool.
//
// A test's fault (`before_task`, island_faults.hpp) runs before each task on the task's rank; what
// it throws fails the task as the task's own exception would.
// Built only when OCP_GROUP_MPI is on.
#include "ocp_group/search/island_faults.hpp"
#include "ocp_group/search/mpi_session.hpp"
#include "ocp_group/support/task_runner.hpp"

namespace ocp_group::mpi {

class MpiTaskRunner final : public TaskRunner {
 public:
  explicit MpiTaskRunner(const Session& session, std::function<void(int task, int rank)> before_task = {});
  std::vector<ProcessTaskResult> run(int count, const Task& task, const std::function<bool()>& stop,
                                     const TaskDone& done) override;
  bool agree_stop(bool local) override { return session_.maximum(local ? 1 : 0) != 0; }
  std::string lead(const std::string& mine) override { return broadcast_bytes(mine); }  // rank 0 leads
  int workers() const override { return session_.size(); }
  int ranks() const override { return session_.size(); }

 private:
  const Session& session_;
  std::function<void(int task, int rank)> before_task_;  // a test's fault, or empty
};

}  // namespace ocp_group::mpi
