#include "ocp_group/problem/problem.hpp"

namespace ocp_group {


}  // namespace ocp_group
