#pragma once
// Route classes: which way round each obstacle each robot goes and how each pair of robots winds
// round each other. Two trajectories of one class are (usually) in the basin of the same local
// optimum; the refinement stage starts from the best trajectory of each of several classes.
#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "ocp_group/problem/evaluation.hpp"
#include "ocp_group/problem/group.hpp"

namespace ocp_group {

// The class of a trajectory (rows [t, x, …]): for every robot and obstacle, then every pair, the
// angle swept by the relative position, in half turns rounded to the nearest integer, written as
// "o:+1-1,0+1|p:-1" (obstacles robot by robot, then pairs).
std::string route_class(const Group& group, const Trajectory& trajectory);

// The best search vector seen for each route class.
class RouteArchive {
 public:
  struct Entry {
    std::string route;
    double value = 0.0;
    Eigen::VectorXd q;
  };
  // Keeps q if it beats the class's best. Returns true if it was kept.
  bool offer(const std::string& route, double value, const Eigen::VectorXd& q);
  // At most `count` entries, best value first.
  std::vector<Entry> best(int count) const;
  int size() const { return static_cast<int>(entries_.size()); }

 private:
  std::map<std::string, Entry> entries_;
};

}  // namespace ocp_group
