// Faults of the machine, seen from the library: a thread that cannot start, a full disk, debris
// of a killed run. Each ends with a message naming the cause, never a hang.
#include <chrono>
#include <thread>
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "ocp_group/output/output.hpp"
#include "ocp_group/output/output_directory.hpp"
#include "ocp_group/support/worker_pool.hpp"

using namespace ocp_group;
namespace fs = std::filesystem;

TEST_CASE("a worker thread that cannot start is an error, not a deadlock", "[faults]") {
  int started = 0;
  const WorkerPool::ThreadStarter third_fails = [&](std::function<void()> loop) {
    if (++started == 3) throw std::system_error(EAGAIN, std::generic_category(), "thread creation");
    return std::thread(std::move(loop));
  };
  REQUIRE_THROWS_WITH(WorkerPool(6, third_fails),
                      Catch::Contains("cannot start worker thread 4 of 6") && Catch::Contains("fewer --threads"));
  // The pool still works when every thread starts.
  WorkerPool pool(3);
  std::atomic<int> sum{0};
  pool.run(10, [&](int i, int) { sum += i; });
  REQUIRE(sum == 45);
}

TEST_CASE("a worker pool returns only when every helper runs, so that a fork finds none starting", "[faults]") {
  // A helper still starting is inside the allocator (thread stacks, the sanitizers' thread state);
  // a fork then hands the child a locked allocator. Each helper here is slow to start.
  std::atomic<int> entered{0};
  const WorkerPool::ThreadStarter slow_start = [&](std::function<void()> loop) {
    return std::thread([&entered, loop = std::move(loop)] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      ++entered;
      loop();
    });
  };
  WorkerPool pool(4, slow_start);
  CHECK(entered == 3);
}

TEST_CASE("a full disk is named as the cause", "[faults]") {
  const int fd = ::open("/dev/full", O_WRONLY);
  REQUIRE(fd >= 0);
  REQUIRE_FALSE(write_all(fd, std::string(100000, 'x')));
  REQUIRE(errno == ENOSPC);
  ::close(fd);
  REQUIRE_THROWS_WITH(write_file_atomically("/nonexistent-dir/summary.yaml", "x"),
                      Catch::Contains("/nonexistent-dir/summary.yaml") && Catch::Contains("No such file"));
}

TEST_CASE("an output directory is replaced whole and refuses foreign content", "[faults]") {
  const fs::path dir = fs::temp_directory_path() / ("ocp_group_test_outdir_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "out" / "run-03");
  std::ofstream(dir / "out" / "series.yaml") << "runs: 3\n";
  // Debris of a process that no longer exists (pid 2^22 + 1 is above Linux's default pid_max).
  fs::create_directories(dir / ".out.staging.4194305");
  {
    OutputDirectory out(dir / "out");
    REQUIRE_FALSE(fs::exists(dir / ".out.staging.4194305"));
    REQUIRE(fs::is_directory(out.staging()));
    std::ofstream(out.staging() / "summary.yaml") << "new\n";
    out.publish();
  }
  REQUIRE(fs::exists(dir / "out" / "summary.yaml"));
  REQUIRE_FALSE(fs::exists(dir / "out" / "run-03"));
  REQUIRE_FALSE(fs::exists(dir / "out" / "series.yaml"));
  {
    OutputDirectory unpublished(dir / "out");  // a failed run leaves the earlier set alone
  }
  REQUIRE(fs::exists(dir / "out" / "summary.yaml"));
  REQUIRE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "thesis.tex") << "x\n";
  REQUIRE_THROWS_AS(OutputDirectory(dir / "mine"), OutputDirectoryError);
  fs::remove_all(dir);
}
