#pragma once
// The output directory of one command as one consistent set. Everything is written into a fresh
// staging directory beside the target, which replaces the target whole at the end (an atomic
// exchange where the file system has one). So a new run never leaves files of an earlier run
// beside its own, two processes writing the same target leave one complete set (the last to
// finish), and a killed run leaves the target as it was.
#include <filesystem>
#include <stdexcept>

namespace ocp_group {

// The target cannot be used as given (it holds files that are not an earlier run, or is a file).
class OutputDirectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputDirectory {
 public:
  // Checks the target and creates the staging directory, so that an unusable target is found
  // before any work: throws OutputDirectoryError for a target that must not be replaced, and
  // std::runtime_error (with the system's reason) when the staging directory cannot be created.
  // Staging directories left by killed processes for the same target are removed.
  explicit OutputDirectory(const std::filesystem::path& target);
  // The constructor's checks of the target alone, creating nothing (ocp_group --check): the target
  // as absolute path, or OutputDirectoryError.
  static std::filesystem::path check_target(const std::filesystem::path& target);
  ~OutputDirectory();  // removes the staging directory unless it was published
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  // Replaces the target by the staging directory and removes the earlier content.
  void publish();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool published_ = false;
};

}  // namespace ocp_group
