#pragma once
// SIGINT, SIGTERM, SIGHUP: the first stops the search; the best so far is still written whole. The
// same signal again ends the program at once.
#include <string>

namespace ocp_group::app {

void install_signal_handlers();

// The number of the first signal that arrived, 0 for none.
int caught_signal();

// A signal that did not stop a search (it came during verification or writing) is still told.
// `stage`: the stage the signal cut ("" when every stage had finished). "" when no signal came.
std::string signal_info(const std::string& stage, bool evaluating);

}  // namespace ocp_group::app
