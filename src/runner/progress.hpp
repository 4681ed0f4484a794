#pragma once
// Progress of a run on stderr. On a terminal: one line redrawn in place ('\r') with a
// bar, percentage, steps/s, MLUPS and the time left. Otherwise (logs, CI): a plain line
// about every 5 s. Cheap enough to call every step.
#include <chrono>
#include <cstdio>
#include <string>

namespace thermosed {

class Progress {
 public:
  // `nodes_per_step`: lattice nodes updated per step (nx * ny), for MLUPS.
  Progress(long total_steps, long nodes_per_step, bool quiet);
  // The same writing to `out`, as a terminal or not (tests).
  Progress(long total_steps, long nodes_per_step, bool quiet, std::FILE* out, bool terminal);

  // Steps done so far (absolute, not an increment).
  void update(long step);
  // Ends the display: erases the redrawn bar on a terminal (the caller prints the summary).
  void finish();

  double stepsPerSecond() const;  // mean since construction
  // "12%  3400 steps/s  13.9 MLUPS  0:42 left", as shown.
  std::string statusText() const;

 private:
  using Clock = std::chrono::steady_clock;
  void draw();

  long total_, nodes_;
  bool quiet_, terminal_;
  std::FILE* out_;
  long step_ = 0;
  Clock::time_point start_, last_draw_;
  bool drawn_ = false, finished_ = false;
  std::size_t last_width_ = 0;
};

// "1:02:03", "4:05", "0:07" (seconds rounded up).
std::string formatDuration(double seconds);

}  // namespace thermosed
