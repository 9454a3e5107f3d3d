// The command under hostile input, faults and signals: every case is refused with a message and
// exit 1 (or 2 for the machine's faults) before any work, or ends truthfully. One table of bad
// command lines; problem files that are bad are in tests/bad_problems/ (test_problem_loader.cpp).
#include <catch2/catch.hpp>
#include <signal.h>
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "cli_helpers.hpp"
#include "test_helpers.hpp"

using namespace ocp_group::test::cli;
using ocp_group::test::source_path;

namespace {

std::string repeat(const std::string& item, int count) {
  std::string out;
  for (int i = 0; i < count; ++i) out += (i ? "," : "") + item;
  return out;
}

// The three-robot crossing driven straight: targets reached at t = 1, r1 and r3 meet at t = 0.5.
const std::string kCrossing = source_path("tests/problems/three_robot_crossing.yaml");
const std::string kCrossingStraight = repeat("10", 14) + "," + repeat("0", 14) + "," + repeat("10", 14) + ",0";

bool has_staging_debris(const fs::path& parent) {
  for (const auto& e : fs::directory_iterator(parent))
    if (e.path().filename().string().find(".staging.") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("bad command lines exit 1 naming the fault, before any work and writing nothing", "[cli][hostile]") {
  const fs::path dir = fresh_dir("hostile_cli"), out = dir / "out";
  fs::create_directories(dir / "a_directory");
  fs::create_directories(dir / "foreign");
  std::ofstream(dir / "foreign" / "notes.txt") << "mine\n";
  std::ofstream(dir / "big.yaml") << std::string(2 << 20, '#') << "\n";
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0600) == 0);
  const std::string problem = source_path("data/paper_two_robots.yaml");
  const std::string o = " --out " + out.string();
  struct Case {
    const char* name;
    std::string args;
    const char* text;
  };
  const Case cases[] = {
      {"seed 2^63", "--seed 9223372036854775808" + o, "--seed: must be an integer in [0, 9223372036854775807]"},
      {"seed 2^64", "--seed 18446744073709551616" + o, "--seed: must be an integer"},
      {"negative seed", "--seed -1" + o, "--seed: must be an integer"},
      {"seeds of a series past 2^63", "--seed 9223372036854775807 --runs 2" + o, "must stay below 2^63"},
      {"huge evaluation budget", "--max-evaluations 99999999999999999999" + o, "--max-evaluations: must be an integer"},
      {"threads 2^32 + 1", "--threads 4294967297" + o, "--threads"},
      {"empty --evaluate", "--evaluate ''" + o, "the vector is empty"},
      {"NaN in --evaluate", "--evaluate " + repeat("nan", 11) + o, "must be finite"},
      {"inf in --evaluate", "--evaluate 0.5,0.5,0.5,0.5,0.5,0.5,inf,1,1,1,1" + o, "must be finite"},
      {"-inf in --evaluate", "--evaluate 0.5,0.5,0.5,0.5,0.5,0.5,-inf,1,1,1,1" + o, "must be finite"},
      {"negative final time", "--evaluate 0.5,0.5,0.5,0.5,0.5,0.5,-3,1,1,1,1" + o,
       "component 7 (q_T) is -3, outside the pmp search box [-2, 1]"},
      {"direct node outside its box", "--method direct --evaluate " + repeat("25", 44) + ",0" + o,
       "outside the direct search box [-20, 20]"},
      {"a directory as the problem", (dir / "a_directory").string() + o, "is a directory, not a problem file"},
      {"a FIFO as the problem", (dir / "fifo").string() + o, "is not a regular file"},
      {"/dev/zero as the problem", "/dev/zero" + o, "is not a regular file"},
      {"a huge problem file", (dir / "big.yaml").string() + o, "the limit for a problem file is 1048576 bytes"},
      {"empty --out", problem + " --out ''", "--out must name a directory"},
      {"--out holding foreign files", problem + " --out " + (dir / "foreign").string(), "not an ocp_group run"},
      {"NaN margin", "--constraints hard --margin nan" + o, "--margin: must be a finite number in [0, 1000], got 'nan'"},
      {"infinite margin", "--constraints hard --margin inf" + o, "--margin: must be a finite number"},
      {"margin with trailing text", "--constraints hard --margin 0.1x" + o, "--margin: must be a finite number"},
      {"a margin no path can keep", "--constraints hard --margin 1000" + o,
       "refine.margin 1000 cannot be kept: robot 'r1' starts 3.38516 from an obstacle's edge"},
      {"a margin the robots' starts break", "--constraints hard --margin 12.5" + o,
       "cannot be kept: robot 'r1' starts 14.1421 from another robot, closer than min_distance + margin = 14.5"},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.name) {
      const auto start = std::chrono::steady_clock::now();
      const Run r = run(c.args, dir);
      INFO(r.err);
      REQUIRE(r.code == 1);
      REQUIRE_THAT(r.err, Catch::Contains(c.text));
      REQUIRE(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));  // refused, not run
      REQUIRE_FALSE(fs::exists(out));
      REQUIRE_FALSE(has_staging_debris(dir));
      REQUIRE(fs::exists(dir / "foreign" / "notes.txt"));
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("an output directory that cannot be made is exit 2 before the search", "[cli][hostile]") {
  const fs::path dir = fresh_dir("unwritable");
  fs::create_directories(dir);
  std::ofstream(dir / "a_file") << "x\n";
  const auto start = std::chrono::steady_clock::now();
  // Generations enough for minutes of work: the refusal must come first.
  const Run r = run("--generations 100000 --quiet --out " + (dir / "a_file" / "out").string(), dir);
  INFO(r.err);
  REQUIRE(r.code == 2);
  REQUIRE_THAT(r.err, Catch::Contains("a_file"));
  REQUIRE(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
  fs::remove_all(dir);
}

TEST_CASE("the output directory holds one run's files only", "[cli][hostile]") {
  const fs::path dir = fresh_dir("one_set"), out = dir / "out";
  const std::string common = " --quiet --integrator rk4 --generations 1 --refine none --out " + out.string();
  SECTION("a two-run series after a three-run series leaves no run-03") {
    REQUIRE(run("--runs 3" + common, dir).code == 0);
    REQUIRE(fs::exists(out / "run-03"));
    REQUIRE(run("--runs 2" + common, dir).code == 0);
    REQUIRE(fs::exists(out / "run-02"));
    REQUIRE_FALSE(fs::exists(out / "run-03"));
    REQUIRE(YAML::LoadFile((out / "series.yaml").string())["runs"].as<int>() == 2);
  }
  SECTION("an evaluation after a search leaves no log.csv of the search") {
    REQUIRE(run("--method direct" + common, dir).code == 0);
    REQUIRE(fs::exists(out / "log.csv"));
    const Run r = run("--method direct --evaluate " + repeat("1", 44) + ",0" + common, dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    REQUIRE_FALSE(fs::exists(out / "log.csv"));
    REQUIRE(YAML::LoadFile((out / "summary.yaml").string())["mode"].as<std::string>() == "evaluate");
  }
  SECTION("two processes writing one directory leave one complete set") {
    const pid_t a = spawn({"--seed", "1", "--refine", "none", "--quiet", "--integrator", "rk4", "--generations", "3", "--out", out.string()});
    const pid_t b = spawn({"--seed", "2", "--refine", "none", "--quiet", "--integrator", "rk4", "--generations", "3", "--out", out.string()});
    int status = 0;
    REQUIRE(::waitpid(a, &status, 0) == a);
    REQUIRE(WEXITSTATUS(status) == 0);
    REQUIRE(::waitpid(b, &status, 0) == b);
    REQUIRE(WEXITSTATUS(status) == 0);
    // The log's last best is the summary's J: both files come from the same run.
    const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
    std::ifstream log(out / "log.csv");
    std::string line, last;
    while (std::getline(log, line)) last = line;
    const double best = std::stod(last.substr(last.find(',', last.find(',') + 1) + 1));
    REQUIRE(best == Approx(s["J"].as<double>()).epsilon(1e-9));
  }
  for (const auto& e : fs::recursive_directory_iterator(dir))
    REQUIRE(e.path().filename().string().find(".tmp.") == std::string::npos);
  REQUIRE_FALSE(has_staging_debris(dir));
  fs::remove_all(dir);
}

TEST_CASE("a killed run leaves the earlier output whole and its debris is cleared", "[cli][hostile]") {
  const fs::path dir = fresh_dir("killed"), out = dir / "out";
  REQUIRE(run("--quiet --integrator rk4 --generations 1 --refine none --seed 5 --out " + out.string(), dir).code == 0);
  const std::string before = slurp(out / "summary.yaml");
  const pid_t pid = spawn({"--quiet", "--refine", "none", "--generations", "100000", "--out", out.string()});
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  REQUIRE(::kill(pid, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(slurp(out / "summary.yaml") == before);
  REQUIRE(has_staging_debris(dir));  // SIGKILL cannot be handled ...
  REQUIRE(run("--quiet --integrator rk4 --generations 1 --refine none --seed 6 --out " + out.string(), dir).code == 0);
  REQUIRE_FALSE(has_staging_debris(dir));  // ... the next run into the same place clears it
  REQUIRE(YAML::LoadFile((out / "summary.yaml").string())["seed"].as<int>() == 6);
  fs::remove_all(dir);
}

TEST_CASE("SIGTERM and SIGHUP stop the search like SIGINT", "[cli][hostile]") {
  for (const int signo : {SIGTERM, SIGHUP}) {
    DYNAMIC_SECTION("signal " << signo) {
      const fs::path dir = fresh_dir("signal_" + std::to_string(signo)), out = dir / "out";
      fs::create_directories(dir);
      const pid_t pid = spawn({"--method", "pmp", "--refine", "none", "--generations", "100000", "--quiet", "--out", out.string()});
      std::this_thread::sleep_for(std::chrono::milliseconds(1200));
      REQUIRE(::kill(pid, signo) == 0);
      int status = 0;
      REQUIRE(::waitpid(pid, &status, 0) == pid);
      REQUIRE(WIFEXITED(status));
      REQUIRE(WEXITSTATUS(status) == 128 + signo);
      const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
      REQUIRE(s["interrupted"].as<bool>());
      REQUIRE_THAT(s["signal"].as<std::string>(),
                   Catch::Contains(signo == SIGTERM ? "SIGTERM" : "SIGHUP") && Catch::Contains("stopped the search"));
      REQUIRE(s["best_vector"].size() == 11u);
      REQUIRE(fs::exists(out / "trajectory.csv"));
      REQUIRE(fs::exists(out / "log.csv"));
      REQUIRE_FALSE(has_staging_debris(dir));
      fs::remove_all(dir);
    }
  }
}

TEST_CASE("robots passing through each other are constraints_violated, not solved", "[cli][hostile]") {
  const fs::path dir = fresh_dir("crossing"), out = dir / "out";
  const Run r = run("--method direct --quiet --evaluate " + kCrossingStraight + " --out " + out.string() + " " + kCrossing, dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string expected = "robots r1 and r3 pass 0.00 apart at t = 0.50 s, d = 1.5";
  REQUIRE_THAT(r.out, Catch::Contains("constraints_violated (" + expected));
  REQUIRE_THAT(r.err, Catch::Contains("constraints_violated: " + expected));
  const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
  REQUIRE(s["status"].as<std::string>() == "constraints_violated");
  REQUIRE_THAT(s["message"].as<std::string>(), Catch::StartsWith(expected));
  REQUIRE(s["terminal_error"].as<double>() < 0.01);  // the targets are reached
  const YAML::Node c = s["verified"]["constraints"];
  REQUIRE_FALSE(c["kept"].as<bool>());
  REQUIRE(c["closest_robots"]["distance"].as<double>() < 1e-6);
  REQUIRE(c["closest_robots"]["t"].as<double>() == Approx(0.5).margin(1e-3));
  fs::remove_all(dir);
}

TEST_CASE("a signal after the search is reported and the complete result kept", "[cli][hostile]") {
  const fs::path dir = fresh_dir("late_signal"), out = dir / "out";
  fs::create_directories(dir);
  int err_pipe[2];
  REQUIRE(::pipe(err_pipe) == 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, err_pipe[0]);
  // No refinement: a signal before it would cut it (interrupted: true, "stopped the refinement").
  std::vector<std::string> args = {kExe, source_path("tests/problems/long_verification.yaml"), "--threads", "1",
                                   "--refine", "none", "--out", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, kExe.c_str(), &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  ::close(err_pipe[1]);
  // The progress line of the last generation: the search is over, the verification begins.
  std::string seen;
  char buffer[256];
  while (seen.find("generation 0/0") == std::string::npos) {
    const ssize_t n = ::read(err_pipe[0], buffer, sizeof buffer);
    REQUIRE(n > 0);
    seen.append(buffer, static_cast<std::size_t>(n));
  }
  // Let the search return first (the reader may have been woken before the writer went on).
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  REQUIRE(::kill(pid, SIGTERM) == 0);
  while (::read(err_pipe[0], buffer, sizeof buffer) > 0) {
  }
  ::close(err_pipe[0]);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 128 + SIGTERM);
  const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
  REQUIRE_FALSE(s["interrupted"].as<bool>());
  REQUIRE(s["stop_reason"].as<std::string>() == "generations");
  REQUIRE_THAT(s["signal"].as<std::string>(), Catch::StartsWith("SIGTERM arrived after the search"));
  fs::remove_all(dir);
}

TEST_CASE("a signal during the refinement is marked interrupted with its stage", "[cli][hostile][signal]") {
  const fs::path dir = fresh_dir("refinement_signal"), out = dir / "out";
  fs::create_directories(dir);
  // No search to speak of, and a refinement of many seconds (1000 intervals): the signal cuts it.
  const pid_t pid = spawn({"--method", "direct", "--generations", "0", "--intervals", "1000", "--quiet", "--out",
                           out.string()});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  REQUIRE(::kill(pid, SIGTERM) == 0);
  const auto signalled = std::chrono::steady_clock::now();
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CHECK(std::chrono::steady_clock::now() - signalled < std::chrono::seconds(5));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 128 + SIGTERM);
  const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
  REQUIRE(s["interrupted"].as<bool>());
  CHECK(s["interrupted_stage"].as<std::string>() == "refinement");
  CHECK(s["signal"].as<std::string>() == "SIGTERM stopped the refinement");
  CHECK_THAT(s["message"].as<std::string>(), Catch::Contains("not a finished solve"));
  fs::remove_all(dir);
}

TEST_CASE("progress counts the generations that will run", "[cli][hostile]") {
  const fs::path dir = fresh_dir("progress_count"), out = dir / "out";
  // The paper's direct.generations is 1024; with refinement the search stops at 48.
  const Run r = run("--method direct --out " + out.string(), dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("generation 48/48"));
  CHECK_THAT(r.err, !Catch::Contains("/1024"));
  fs::remove_all(dir);
}

TEST_CASE("an address-space limit too small for the linear solver is exit 2 with a message", "[cli][hostile]") {
  if (ocp_group::test::sanitized()) return;  // the sanitizers' shadow memory needs far more address space
  const fs::path dir = fresh_dir("address_space"), out = dir / "out";
  fs::create_directories(dir);
  // Before: OpenBLAS retried its 128 MiB buffer for ever inside MUMPS (or MUMPS crashed).
  const std::string command = "ulimit -v 300000; " + kExe + " --method direct --quiet --out " + out.string() + " 2> " +
                              (dir / "err.txt").string() + " > /dev/null";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(("/bin/sh -c '" + command + "'").c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
  CHECK_THAT(slurp(dir / "err.txt"), Catch::Contains("out of memory") && Catch::Contains("ulimit -v"));
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}
