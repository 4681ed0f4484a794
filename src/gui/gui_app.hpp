#pragma once
// `thermosed run CASE --gui [--script FILE]`: the interactive window. Returns the exit
// status: 0 closed or quit, 1 no window could be opened (no display) or a script action
// failed, 2 a bad case or script (nothing opened).
#include "gui/gui_session.hpp"
#include "util/cpu_usage.hpp"

namespace thermosed {

int runGui(const GuiOptions& options);

// `bench gui`: the window open on `spec`, playing, for `seconds` after a short warm-up,
// the view redrawn at most `redraw_hz` times a second. Needs a display (xvfb-run).
struct WindowRunFigures {
  long steps = 0;
  double wall_s = 0, steps_per_s = 0;
  double snapshots_per_s = 0;  // published by the simulation
  double view_rate = 0;        // drawn by the window (last half second)
  double frames_per_s = 0;     // window frames
  double draw_ms = 0;          // last VTK draw of the field
  double longest_frame_ms = 0; // the longest window frame's work, its wait for events left out
  CpuUsage cpu;                // CPU time used during the measurement, per thread name and process
};
struct WindowRunOptions {
  double seconds = 4.0;
  double redraw_hz = 10.0;
  int sim_threads = 0;   // the simulation's OpenMP threads; 0: all
  double max_fps = 60.0; // window frames per second at most
};
WindowRunFigures measureWindowRun(const CaseSpec& spec, const LatticeSetup& setup, const WindowRunOptions& options);

}  // namespace thermosed
