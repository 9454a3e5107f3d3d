#include "ocp_group/support/task_runner.hpp"

#include <algorithm>

namespace ocp_group {

ProcessTaskRunner::ProcessTaskRunner(int processes) : processes_(std::max(1, processes)) {}

std::vector<ProcessTaskResult> ProcessTaskRunner::run(int count, const Task& task, const std::function<bool()>& stop,
                                                      const TaskDone& done) {
  return run_tasks(count, count == 1 ? 1 : processes_, task, stop, done);
}

}  // namespace ocp_group
