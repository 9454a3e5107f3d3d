#include "ocp_group/support/process_pool.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace ocp_group {

namespace {

// In a worker process: the read end of the pipe its parent writes to (or closes) to ask it to stop.
int g_parent_stop_fd = -1;

// A child's message: one byte (1: bytes follow, 0: an error message follows), then the payload.
void write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) _exit(3);
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

[[noreturn]] void run_child(int fd, int i, const std::function<std::string(int, bool)>& task) {
  std::string payload;
  char ok = 1;
  try {
    payload = task(i, true);
  } catch (const std::exception& e) {
    ok = 0;
    payload = e.what();
  } catch (...) {
    ok = 0;
    payload = "unknown exception";
  }
  write_all(fd, &ok, 1);
  write_all(fd, payload.data(), payload.size());
  ::close(fd);
  _exit(0);  // no atexit handlers, no flush of the parent's stdio buffers
}

struct Child {
  pid_t pid = -1;
  int fd = -1;
  int stop_fd = -1;  // the parent's end of the child's stop pipe
  int task = -1;
  std::string received;
  bool told_to_stop = false;
};

ProcessTaskResult collect(Child& c) {
  int status = 0;
  while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  ProcessTaskResult r;
  if (WIFSIGNALED(status)) {
    r.error = "worker process ended by signal " + std::to_string(WTERMSIG(status));
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    r.error = "worker process exited with status " + std::to_string(WEXITSTATUS(status));
  } else if (c.received.empty()) {
    r.error = "worker process sent no result";
  } else {
    r.ok = c.received[0] == 1;
    (r.ok ? r.bytes : r.error) = c.received.substr(1);
  }
  return r;
}

using TaskFn = std::function<std::string(int, bool)>;
using DoneFn = std::function<void(int, const ProcessTaskResult&)>;

// A task that never ran says so.
void mark_not_run(std::vector<ProcessTaskResult>& results) {
  for (ProcessTaskResult& r : results)
    if (!r.ok && r.error.empty()) r.error = "not run: stopped";
}

// processes <= 1: every task in this process, one after another, until a stop.
void run_here(int count, const TaskFn& task, const std::function<bool()>& stopped, const DoneFn& done,
              std::vector<ProcessTaskResult>& results) {
  for (int i = 0; i < count && !stopped(); ++i) {
    try {
      results[i].bytes = task(i, false);
      results[i].ok = true;
    } catch (const std::exception& e) {
      results[i].error = e.what();
    }
    if (done) done(i, results[i]);
  }
}

// Forks the worker process of task `i`; in the child, runs it and never returns.
Child start_child(int i, const TaskFn& task, const std::vector<Child>& running) {
  int fds[2], stop_fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  // A socket pair, so that telling a child that has already exited gives EPIPE, not SIGPIPE.
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, stop_fds) != 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int f : {fds[0], fds[1], stop_fds[0], stop_fds[1]}) ::close(f);
    throw std::runtime_error(std::string("cannot start a worker process: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    ::close(stop_fds[1]);
    for (const Child& c : running) {
      ::close(c.fd);
      ::close(c.stop_fd);
    }
    g_parent_stop_fd = stop_fds[0];
    run_child(fds[1], i, task);
  }
  ::close(fds[1]);
  ::close(stop_fds[0]);
  return {pid, fds[0], stop_fds[1], i, {}, false};
}

// Waits up to 100 ms for the running children's messages; a child whose message has ended is
// collected into its task's result (and reported) and leaves `running`.
void receive(std::vector<Child>& running, std::vector<ProcessTaskResult>& results, const DoneFn& done) {
  std::vector<pollfd> polls;
  for (const Child& c : running) polls.push_back({c.fd, POLLIN, 0});
  const int ready = ::poll(polls.data(), polls.size(), 100);
  if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
  for (std::size_t k = running.size(); k-- > 0;) {
    if (!(polls[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    char buffer[1 << 16];
    const ssize_t n = ::read(running[k].fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n > 0) {
      running[k].received.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    ::close(running[k].fd);  // end of the child's message
    ::close(running[k].stop_fd);
    Child c = std::move(running[k]);
    running.erase(running.begin() + static_cast<long>(k));
    results[c.task] = collect(c);
    if (done) done(c.task, results[c.task]);
  }
}

// A parent told to stop passes it on through the child's stop pipe (worker_told_to_stop): a
// child's own copy of the stop token does not see a signal sent to the parent alone, and a
// signal would reach whatever handler the child inherited.
void tell_to_stop(std::vector<Child>& running) {
  for (Child& c : running)
    if (!c.told_to_stop) {
      const char byte = 1;
      [[maybe_unused]] const ssize_t w = ::send(c.stop_fd, &byte, 1, MSG_NOSIGNAL);
      c.told_to_stop = true;
    }
}

}  // namespace

std::vector<ProcessTaskResult> run_tasks(int count, int processes, const TaskFn& task,
                                         const std::function<bool()>& stop, const DoneFn& done) {
  std::vector<ProcessTaskResult> results(count);
  const std::function<bool()> stopped = [&] { return stop && stop(); };
  if (processes <= 1) {
    run_here(count, task, stopped, done, results);
    mark_not_run(results);
    return results;
  }
  std::vector<Child> running;
  int next = 0;
  while (next < count || !running.empty()) {
    while (next < count && static_cast<int>(running.size()) < processes && !stopped()) {
      running.push_back(start_child(next, task, running));
      ++next;
    }
    if (running.empty()) break;  // stopped before the rest started
    receive(running, results, done);
    if (stopped()) tell_to_stop(running);
  }
  mark_not_run(results);
  return results;
}

bool worker_told_to_stop() {
  if (g_parent_stop_fd < 0) return false;
  pollfd p{g_parent_stop_fd, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0;  // a byte from the parent, or its end closed (the parent is gone)
}

ByteWriter& ByteWriter::put(double v) {
  raw(&v, sizeof v);
  return *this;
}
ByteWriter& ByteWriter::put(long long v) {
  raw(&v, sizeof v);
  return *this;
}
ByteWriter& ByteWriter::put(const std::string& s) {
  put(static_cast<long long>(s.size()));
  raw(s.data(), s.size());
  return *this;
}
ByteWriter& ByteWriter::put(const std::vector<double>& v) {
  put(static_cast<long long>(v.size()));
  raw(v.data(), v.size() * sizeof(double));
  return *this;
}

void ByteReader::raw(void* p, std::size_t n) {
  if (n > in_.size() - at_) throw std::runtime_error("a task's result record is shorter than its fields");
  if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not get
  std::memcpy(p, in_.data() + at_, n);
  at_ += n;
}
double ByteReader::real() {
  double v = 0.0;
  raw(&v, sizeof v);
  return v;
}
long long ByteReader::integer() {
  long long v = 0;
  raw(&v, sizeof v);
  return v;
}
std::string ByteReader::text() {
  const long long n = integer();
  if (n < 0 || static_cast<std::size_t>(n) > in_.size() - at_) throw std::runtime_error("a task's result record has a bad length");
  std::string s(in_.data() + at_, static_cast<std::size_t>(n));
  at_ += static_cast<std::size_t>(n);
  return s;
}
std::vector<double> ByteReader::reals() {
  const long long n = integer();
  if (n < 0 || static_cast<std::size_t>(n) > (in_.size() - at_) / sizeof(double))
    throw std::runtime_error("a task's result record has a bad length");
  std::vector<double> v(static_cast<std::size_t>(n));
  raw(v.data(), v.size() * sizeof(double));
  return v;
}

}  // namespace ocp_group
