#pragma once
// Independent tasks in forked worker processes, at most `processes` at once. The refinement's
// NLP solves use it: IPOPT's linear solver (MUMPS) keeps global state, so threads cannot run two
// solves at once, but processes can. A child inherits the parent's memory (the problem, the
// starts), runs one task and sends its result back as bytes through a pipe.
//
// Forking is never done behind a library caller's back: with processes ≤ 1 every task runs on the
// calling thread, and the command asks for processes explicitly (RefineSettings::processes). Fork
// only from a process whose other threads hold no lock (idle worker pools are fine) and that has
// not initialised MPI.
#include <functional>
#include <string>
#include <vector>

namespace ocp_group {

struct ProcessTaskResult {
  bool ok = false;       // the task returned (in a child: its bytes arrived whole)
  std::string bytes;     // what it returned
  std::string error;     // otherwise: why not (the exception's message, or how the child ended)
};

// Runs task(i, forked) for i in [0, count): `forked` is true in a child process (where the parent's
// threads do not exist: use no thread pool of the parent's). Tasks start in order of i; each
// result is reported to `done` (on the calling thread, in completion order) and returned in order
// of i. When `stop` returns true no further task is started; running ones are told so
// (worker_told_to_stop) and collected when they finish. A task that throws, or a child that dies, gives ok = false.
std::vector<ProcessTaskResult> run_tasks(int count, int processes,
                                         const std::function<std::string(int task, bool forked)>& task,
                                         const std::function<bool()>& stop = {},
                                         const std::function<void(int task, const ProcessTaskResult&)>& done = {});

// In a task running in a worker process: whether the parent has asked it to stop (its stop request
// became true) or has gone. Always false on the calling thread. A task polls it beside its own stop.
bool worker_told_to_stop();

// A small binary record for task results: numbers, strings and vectors written in order and read
// back in the same order (the reader throws std::runtime_error on a short or malformed record).
class ByteWriter {
 public:
  ByteWriter& put(double v);
  ByteWriter& put(long long v);
  ByteWriter& put(const std::string& s);
  ByteWriter& put(const std::vector<double>& v);
  std::string take() { return std::move(out_); }

 private:
  void raw(const void* p, std::size_t n) {
    if (n > 0) out_.append(static_cast<const char*>(p), n);  // an empty vector's data() may be null
  }
  std::string out_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  double real();
  long long integer();
  std::string text();
  std::vector<double> reals();
  bool done() const { return at_ == in_.size(); }

 private:
  void raw(void* p, std::size_t n);
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace ocp_group
