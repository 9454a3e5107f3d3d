#pragma once
// Progress of a long search on stderr: a bar on a terminal, plain lines otherwise, nothing if quiet.
#include <chrono>
#include <string>

#include "ocp_group/optimizer/modified_soma.hpp"

namespace ocp_group::app {

class ProgressReporter {
 public:
  ProgressReporter(bool quiet, int generations, std::string label);
  void update(const GenerationRecord& record);
  void finish();
  // One line of a later stage (the refinement's screened starts and finalists), below the bar.
  void line(const std::string& stage, const std::string& message);

 private:
  bool quiet_;
  bool terminal_;
  int generations_;
  std::string label_;
  std::chrono::steady_clock::time_point last_line_;
  bool bar_drawn_ = false;
};

}  // namespace ocp_group::app
