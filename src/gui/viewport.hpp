#pragma once
// The field view's place in the window: the texture copied (a framebuffer blit, in ImGui's
// draw order) into the space right of the panels, with zoom (mouse wheel, about the cursor) and pan (right or
// middle drag) as a crop of the texture, so the domain's aspect ratio stays what the scene
// drew. Window pixels are counted from the top left.
#include <Eigen/Core>

#include <optional>

#include "gui/field_view.hpp"

struct ImDrawList;
struct ImDrawCmd;

namespace thermosed {

class Viewport {
 public:
  // Draws the image into the current ImGui window's remaining space; resizes `view` to it.
  // Returns the lattice point under a left click on the image, if there was one.
  std::optional<LatticePick> draw(FieldView& view);
  void fit() { zoom_ = 1.0, cx_ = cy_ = 0.5; }
  // The window rect the image fills at the last draw: top-left corner and size.
  Eigen::Vector2d origin() const { return origin_; }
  Eigen::Vector2d size() const { return size_; }
  double zoom() const { return zoom_; }
  // Zooms by `factor` (the total zoom kept within 1 ... 64) keeping the texture point under
  // window pixel `w` where it is: what the mouse wheel does.
  void zoomAbout(const Eigen::Vector2d& w, double factor);

  // Window pixel -> texture pixel and back, with the zoom and pan of the last draw.
  Eigen::Vector2d windowToTexture(const Eigen::Vector2d& w) const;
  Eigen::Vector2d textureToWindow(const Eigen::Vector2d& t) const;
  bool contains(const Eigen::Vector2d& w) const;
  // The lattice point under window pixel `w`.
  std::optional<LatticePick> pick(const FieldView& view, const Eigen::Vector2d& w) const;
  // Under the cursor at the last draw, if it was on the field.
  const std::optional<LatticePick>& hovered() const { return hovered_; }

 private:
  // What the blit, run as an ImGui draw callback, copies where: framebuffer pixels, GL's
  // bottom-left origin.
  struct Blit {
    unsigned fbo = 0;
    int src[4] = {0, 0, 1, 1}, dst[4] = {0, 0, 1, 1};
    bool exact = true;  // one texel per pixel: nearest, no filtering
  };
  static void blitField(const ImDrawList*, const ImDrawCmd* cmd);
  Blit blit_;
  double zoom_ = 1.0, cx_ = 0.5, cy_ = 0.5;  // visible texture rect: centre, half size 0.5 / zoom
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero(), size_ = Eigen::Vector2d::Ones();
  Eigen::Vector2d texture_ = Eigen::Vector2d::Ones();
  std::optional<LatticePick> hovered_;
};

}  // namespace thermosed
