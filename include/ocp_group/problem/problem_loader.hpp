#pragma once
// Reads a problem file (docs/problem-format.md). Every mistake is a ProblemError whose message names
// the file, the line, the key path and what is allowed, e.g.
//   data/x.yaml:12: robots[1].control_lower: must be below control_upper (got -10 >= -20)
#include <stdexcept>
#include <string>

#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

class ProblemError : public std::runtime_error {
 public:
  ProblemError(const std::string& source, int line, const std::string& key_path, const std::string& what);
  const std::string& key_path() const { return key_path_; }
  int line() const { return line_; }

 private:
  std::string key_path_;
  int line_;
};

Problem load_problem(const std::string& path);
// The same from text; `source` names it in messages.
Problem load_problem_from_string(const std::string& yaml, const std::string& source = "<string>");

}  // namespace ocp_group
