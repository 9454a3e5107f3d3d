#include "signals.hpp"

#include <fmt/core.h>

#include <atomic>
#include <csignal>

namespace ocp_group::app {

namespace {

std::atomic<int> g_signal{0};

extern "C" void on_signal(int signo) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signo);
  std::signal(signo, SIG_DFL);  // the same signal again ends the program at once
}

const char* signal_name(int signo) {
  switch (signo) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
  }
  return "signal";
}

}  // namespace

void install_signal_handlers() {
  for (int signo : {SIGINT, SIGTERM, SIGHUP}) std::signal(signo, on_signal);
}

int caught_signal() { return g_signal.load(); }

std::string signal_info(const std::string& stage, bool evaluating) {
  const int signo = g_signal.load();
  if (signo == 0) return std::string();
  const std::string what = !stage.empty() ? "stopped the " + stage
                           : evaluating   ? std::string("arrived during the evaluation; the result is complete")
                                          : std::string("arrived after the search and every later stage had finished; the result is complete");
  return fmt::format("{} {}", signal_name(signo), what);
}

}  // namespace ocp_group::app
