#include "ocp_group/problem.hpp"

#include <cmath>

namespace ocp_group {

int DirectSettings::node_count() const { return static_cast<int>(std::floor(t_plus / dt + 1e-9)) + 1; }

const char* to_string(ObjectiveKind kind) { return kind == ObjectiveKind::kTime ? "time" : "terminal"; }
const char* to_string(Method method) { return method == Method::kPmp ? "pmp" : "direct"; }

}  // namespace ocp_group
