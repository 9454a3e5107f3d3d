#pragma once
// Running the ocp_group command from a test: a fresh scratch directory, exit code, stdout, stderr.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace ocp_group::test::cli {

namespace fs = std::filesystem;

inline const std::string kExe = OCP_GROUP_EXE;
inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ocp_group_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

struct Run {
  int code;
  std::string out, err;
};

inline Run run(const std::string& args, const fs::path& scratch) {
  fs::create_directories(scratch);
  const std::string o = (scratch / "stdout.txt").string(), e = (scratch / "stderr.txt").string();
  const int status = std::system((kExe + " " + args + " > " + o + " 2> " + e + " < /dev/null").c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(o), slurp(e)};
}

// Starts the command with these arguments (no shell, stdout and stderr to /dev/null) and returns its
// process id.
inline pid_t spawn(std::vector<std::string> args) {
  args.insert(args.begin(), kExe);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, kExe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace ocp_group::test::cli
