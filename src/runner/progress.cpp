#include "runner/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace thermosed {

namespace {

constexpr double kTerminalInterval = 0.2;  // s between redraws: smooth, and cheap next to the steps
constexpr double kLogInterval = 5.0;       // s between plain lines
constexpr int kBarWidth = 24;

}  // namespace

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = static_cast<long>(std::ceil(seconds));
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

Progress::Progress(long total_steps, long nodes_per_step, bool quiet)
    : Progress(total_steps, nodes_per_step, quiet, stderr, isatty(fileno(stderr)) != 0) {}

Progress::Progress(long total_steps, long nodes_per_step, bool quiet, std::FILE* out, bool terminal)
    : total_(std::max(0L, total_steps)),
      nodes_(nodes_per_step),
      quiet_(quiet),
      terminal_(terminal),
      out_(out),
      start_(Clock::now()),
      last_draw_(start_) {}

double Progress::stepsPerSecond() const {
  const double t = std::chrono::duration<double>(Clock::now() - start_).count();
  return t > 0 ? step_ / t : 0.0;
}

std::string Progress::statusText() const {
  const double rate = stepsPerSecond();
  const double pct = total_ > 0 ? 100.0 * step_ / total_ : 100.0;
  char buf[160];
  const std::string left = rate > 0 ? formatDuration((total_ - step_) / rate) : "?";
  std::snprintf(buf, sizeof buf, "%3.0f%%  %ld/%ld steps  %.0f steps/s  %.1f MLUPS  %s left", pct, step_, total_, rate,
                rate * nodes_ / 1e6, left.c_str());
  return buf;
}

void Progress::update(long step) {
  step_ = step;
  if (quiet_ || finished_) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since < (terminal_ ? kTerminalInterval : kLogInterval)) return;
  last_draw_ = now;
  draw();
}

void Progress::draw() {
  if (terminal_) {
    const double frac = total_ > 0 ? std::clamp(static_cast<double>(step_) / total_, 0.0, 1.0) : 1.0;
    const int filled = static_cast<int>(frac * kBarWidth);
    std::string line = "\r[" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "] " + statusText();
    const std::size_t width = line.size();
    // Blank out what a longer previous line left behind.
    if (width < last_width_) line += std::string(last_width_ - width, ' ');
    last_width_ = width;
    std::fputs(line.c_str(), out_);
  } else {
    std::fprintf(out_, "progress: %s\n", statusText().c_str());
  }
  std::fflush(out_);
  drawn_ = true;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  // The run loop prints its own summary; only the redrawn bar has to go.
  if (quiet_ || !terminal_ || !drawn_) return;
  std::fputc('\r', out_);
  std::fputs(std::string(last_width_, ' ').c_str(), out_);
  std::fputc('\r', out_);
  std::fflush(out_);
}

}  // namespace thermosed
