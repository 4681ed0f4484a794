#pragma once
// Replays a --script (gui/script.hpp) in the window's loop: a few actions per window frame,
// each waiting for what it started (steps done, their snapshot drawn) before the next.
#include <chrono>
#include <string>
#include <vector>

#include "gui/gui_session.hpp"
#include "gui/panels.hpp"
#include "gui/script.hpp"
#include "gui/viewport.hpp"
#include "gui/view_region.hpp"

namespace thermosed {

class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::vector<ScriptAction> actions) : actions_(std::move(actions)) {}

  // Runs the actions due in this frame (before the window's draw lists are rendered).
  void beforeRender(GuiSession& session, Viewport& viewport, double frame_rate);
  // A screenshot due in this frame, once the frame is drawn: the path, or "".
  std::string screenshotDue() { return std::exchange(screenshot_, {}); }
  // A key to press before the next frame (GLFW code), or 0.
  int keyDue() { return std::exchange(key_, 0); }
  bool quitRequested() const { return quit_; }
  // False when an action timed out or failed (the exit status says so).
  bool ok() const { return ok_; }

 private:
  std::vector<ScriptAction> actions_;
  std::size_t next_ = 0;
  int frames_to_wait_ = 3;  // ImGui lays its windows out over the first frames
  std::chrono::steady_clock::time_point wait_until_{};
  std::string screenshot_;
  int key_ = 0;
  bool settle_key_ = false;  // a pressed key may have started a reset: wait for it before the next action
  bool quit_ = false, ok_ = true;
};

}  // namespace thermosed
