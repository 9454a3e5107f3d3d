#include "ocp_group/output/output_directory.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace ocp_group {

namespace fs = std::filesystem;

namespace {

const char* kStagingTag = ".staging.";

std::string reason() { return std::strerror(errno); }

// A directory a run may replace: absent, empty, or written by ocp_group before.
void check_replaceable(const fs::path& target) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (ec || status.type() == fs::file_type::not_found) return;
  if (status.type() != fs::file_type::directory)
    throw OutputDirectoryError("--out " + target.string() + " exists and is not a directory");
  if (fs::is_empty(target, ec)) return;
  if (fs::exists(target / "summary.yaml") || fs::exists(target / "series.yaml")) return;
  throw OutputDirectoryError("--out " + target.string() +
                             " holds files that are not an ocp_group run, and a run replaces its output directory "
                             "whole; give a new or empty directory");
}

// Staging directories are named .<target>.staging.<pid>; those of dead processes are debris.
void remove_debris(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    std::string pid_text = name.substr(prefix.size());
    if (pid_text.size() > 4 && pid_text.ends_with(".old")) pid_text.resize(pid_text.size() - 4);
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

fs::path OutputDirectory::check_target(const fs::path& target) {
  if (target.empty()) throw OutputDirectoryError("--out must name a directory, got an empty string");
  fs::path resolved = fs::absolute(target).lexically_normal();
  if (resolved.has_filename() == false) resolved = resolved.parent_path();  // "out/" names "out"
  if (resolved == resolved.root_path()) throw OutputDirectoryError("--out must not be the root directory");
  // Replacing the working directory or one above it would leave the caller in a removed directory.
  std::error_code ec;
  const fs::path here = fs::current_path(ec), real_target = fs::weakly_canonical(resolved, ec);
  for (fs::path p = here; !here.empty() && p != p.parent_path(); p = p.parent_path())
    if (p == real_target)
      throw OutputDirectoryError("--out " + target.string() + " is the working directory or holds it; a run replaces "
                                 "its output directory whole, so give a directory below it");
  check_replaceable(resolved);
  const fs::path parent = resolved.parent_path();
  // A mount point cannot be renamed: say so now rather than after the work.
  struct stat target_info {}, parent_info {};
  if (::stat(resolved.c_str(), &target_info) == 0 && ::stat(parent.c_str(), &parent_info) == 0 &&
      target_info.st_dev != parent_info.st_dev)
    throw OutputDirectoryError("--out " + resolved.string() + " is a mount point, which a run cannot replace; give a "
                               "directory below it");
  return resolved;
}

OutputDirectory::OutputDirectory(const fs::path& target) : target_(check_target(target)) {
  const fs::path parent = target_.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create the output directory's parent " + parent.string() + ": " + ec.message());
  std::string prefix = ".";
  prefix += target_.filename().string();
  prefix += kStagingTag;
  remove_debris(parent, prefix);
  staging_ = parent / (prefix + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  if (::mkdir(staging_.c_str(), 0777) != 0)
    throw std::runtime_error("cannot write into " + parent.string() + " (for --out " + target_.string() + "): " + reason());
}

OutputDirectory::~OutputDirectory() {
  if (published_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputDirectory::publish() {
  // Exchange atomically where the file system can; otherwise move the old set aside first. Another
  // process may publish the same target meanwhile: then try again, so the last one wins whole.
  for (int attempt = 0; attempt < 100; ++attempt) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0) {
      published_ = true;
      return;
    }
    if (errno == EEXIST) {
      if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
        std::error_code ec;
        fs::remove_all(staging_, ec);  // now holds the earlier set
        published_ = true;
        return;
      }
      if (errno == ENOENT) continue;  // the target went away in between
    }
    if (errno != EINVAL && errno != ENOSYS && errno != EXDEV && errno != EPERM)
      throw std::runtime_error("cannot move " + staging_.string() + " to " + target_.string() + ": " + reason());
    const fs::path old = staging_.string() + ".old";
    if (::rename(target_.c_str(), old.c_str()) != 0 && errno != ENOENT)
      throw std::runtime_error("cannot replace " + target_.string() + ": " + reason());
    const bool moved = ::rename(staging_.c_str(), target_.c_str()) == 0;
    const int error = errno;
    std::error_code ec;
    fs::remove_all(old, ec);
    if (moved) {
      published_ = true;
      return;
    }
    if (error != EEXIST && error != ENOTEMPTY)
      throw std::runtime_error("cannot move " + staging_.string() + " to " + target_.string() + ": " +
                               std::strerror(error));
  }
  throw std::runtime_error("cannot publish " + target_.string() + ": other processes keep replacing it");
}

}  // namespace ocp_group
