#include "ocp_group/problem/problem.hpp"

namespace ocp_group {

const char* to_string(ObjectiveKind kind) { return kind == ObjectiveKind::kTime ? "time" : "terminal"; }
const char* to_string(Method method) { return method == Method::kPmp ? "pmp" : "direct"; }

}  // namespace ocp_group
