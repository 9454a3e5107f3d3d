#include "progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace ocp_group::app {

ProgressReporter::ProgressReporter(bool quiet, int generations, std::string label)
    : quiet_(quiet), terminal_(::isatty(STDERR_FILENO) != 0), generations_(generations), label_(std::move(label)) {}

void ProgressReporter::update(const GenerationRecord& r) {
  if (quiet_) return;
  const double fraction = generations_ > 0 ? std::min(1.0, static_cast<double>(r.generation) / generations_) : 1.0;
  const double left = fraction > 0.0 ? r.wall_seconds * (1.0 - fraction) / fraction : 0.0;
  if (terminal_) {
    const int width = 30, filled = static_cast<int>(fraction * width);
    fmt::print(stderr, "\r{} [{}{}] gen {}/{} evals {} best {:.6g} left {:.0f}s ", label_, std::string(filled, '#'),
               std::string(width - filled, '.'), r.generation, generations_, r.evaluations, r.best, left);
    std::fflush(stderr);
    bar_drawn_ = true;
    return;
  }
  // Plain lines: at most one every two seconds, plus the first and the last generation.
  const auto now = std::chrono::steady_clock::now();
  if (r.generation != 0 && r.generation != generations_ && now - last_line_ < std::chrono::seconds(2)) return;
  last_line_ = now;
  fmt::print(stderr, "{} generation {}/{} evaluations {} best {:.6g} median {:.6g} time left {:.0f} s\n", label_,
             r.generation, generations_, r.evaluations, r.best, r.median, left);
}

void ProgressReporter::line(const std::string& stage, const std::string& message) {
  if (quiet_) return;
  finish();
  fmt::print(stderr, "{} {}: {}\n", label_, stage, message);
}

void ProgressReporter::finish() {
  if (!quiet_ && bar_drawn_) fmt::print(stderr, "\n");
  bar_drawn_ = false;
}

}  // namespace ocp_group::app
