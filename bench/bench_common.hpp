#pragma once
// Helpers shared by the benchmark programs: repeated timing with the median reported.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <vector>

namespace ocp_group::bench {

// Runs `body` `repeats` times and returns the median wall time in seconds.
inline double median_seconds(int repeats, const std::function<void()>& body) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    body();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// The same in CPU seconds of the calling thread: on a machine shared with other work, a
// single-threaded measurement then excludes the time other processes held the core.
inline double median_cpu_seconds(int repeats, const std::function<void()>& body) {
  auto now = [] {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const double start = now();
    body();
    t.push_back(now() - start);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace ocp_group::bench
