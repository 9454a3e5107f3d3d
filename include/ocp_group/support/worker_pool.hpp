#pragma once
// A fixed set of std::threads that runs batches of tasks. The calling thread takes part as
// worker 0, so a pool of one thread runs everything inline.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ocp_group {

class WorkerPool {
 public:
  // Starts a thread for a helper's loop; tests replace it to see a failure to start one.
  using ThreadStarter = std::function<std::thread(std::function<void()>)>;
  // Throws std::runtime_error, after stopping the helpers already started, if a thread cannot be
  // created (std::thread's std::system_error, e.g. under a process limit).
  explicit WorkerPool(int threads, const ThreadStarter& start = {});
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return threads_; }
  // Runs task(i, worker) for i in [0, count) and returns when all are done. The first exception a
  // task throws is rethrown here after the batch ends.
  void run(int count, const std::function<void(int task, int worker)>& task);

 private:
  void work(int worker);
  void drain(int worker);
  void stop_helpers();

  int threads_;
  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int, int)>* task_ = nullptr;
  int count_ = 0;
  int next_ = 0;
  int unfinished_ = 0;
  long batch_ = 0;
  int started_ = 0;  // helpers that have entered work()
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace ocp_group
