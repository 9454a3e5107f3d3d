#include "ocp_group/support/worker_pool.hpp"

#include <stdexcept>
#include <string>

namespace ocp_group {

WorkerPool::WorkerPool(int threads, const ThreadStarter& start) : threads_(threads < 1 ? 1 : threads) {
  for (int w = 1; w < threads_; ++w) {
    try {
      helpers_.push_back(start ? start([this, w] { work(w); }) : std::thread([this, w] { work(w); }));
    } catch (const std::exception& e) {
      // The helpers already started must end before the exception leaves: a joinable thread in a
      // destroyed vector would terminate the program, and a waiting one would never return.
      stop_helpers();
      throw std::runtime_error("cannot start worker thread " + std::to_string(w + 1) + " of " +
                               std::to_string(threads_) + ": " + e.what() + " (try fewer --threads)");
    }
  }
  // The pool returns only when every helper runs its own loop: a thread still starting is inside
  // the C library's (or a sanitizer's) allocator, and a fork then (the refinement's worker processes)
  // would give the child that allocator locked for ever. GCC 12's AddressSanitizer, whose allocator
  // has no fork handlers, hung a worker that way once in a loaded test run.
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return started_ == static_cast<int>(helpers_.size()); });
}

WorkerPool::~WorkerPool() { stop_helpers(); }

void WorkerPool::stop_helpers() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : helpers_)
    if (t.joinable()) t.join();
}

void WorkerPool::drain(int worker) {
  while (true) {
    int i;
    {
      std::lock_guard lock(mutex_);
      if (next_ >= count_) return;
      i = next_++;
    }
    try {
      (*task_)(i, worker);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      if (--unfinished_ == 0) done_.notify_all();
    }
  }
}

void WorkerPool::work(int worker) {
  {
    std::lock_guard lock(mutex_);
    ++started_;
  }
  done_.notify_all();
  long seen = 0;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || batch_ != seen; });
      if (stop_) return;
      seen = batch_;
    }
    drain(worker);
  }
}

void WorkerPool::run(int count, const std::function<void(int, int)>& task) {
  if (count <= 0) return;
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    count_ = count;
    next_ = 0;
    unfinished_ = count;
    error_ = nullptr;
    ++batch_;
  }
  wake_.notify_all();
  drain(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return unfinished_ == 0; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

}  // namespace ocp_group
