#pragma once
// The ImGui panels beside the field: run controls and readout, parameters with their
// refusals, particles, views, saves, live plots and the help with the shortcuts.
#include <array>
#include <deque>
#include <map>
#include <string>

#include "gui/gui_session.hpp"
#include "gui/viewport.hpp"

namespace thermosed {

// Figures of the window itself, measured by the main loop.
struct FrameFigures {
  double frame_rate = 0;    // window frames per second
  double view_rate = 0;     // new snapshots drawn per second
  double draw_ms = 0;       // last VTK draw of the field
};

// What the panels keep between frames (not part of the run).
struct PanelState {
  char edit[256] = "";
  bool show_help = false;
  bool screenshot_requested = false;
  std::deque<float> kinetic_energy, max_mach;  // live plots, one point per diagnostics refresh
  long last_plot_step = -1;
  int row_count = 5;
  // Views: the min and max typed for each field's fixed colour range, reloaded after an edit.
  std::map<std::string, std::array<double, 2>> range_buffers;
  std::size_t ranges_seen = static_cast<std::size_t>(-1);
};

// Handles the keyboard shortcuts (space, n, s, r, f, h) when no text field has the keyboard.
void handleShortcuts(GuiSession& session, PanelState& state, Viewport& viewport);
// Draws the panels and the viewport (which fills the window right of them).
void drawPanels(GuiSession& session, PanelState& state, Viewport& viewport, const FrameFigures& figures);
// Where saves go: the run's output folder.
std::string savePath(const GuiSession& session, const std::string& name);

}  // namespace thermosed
