#include "gui/view_region.hpp"

#include <algorithm>
#include <cstdio>

namespace thermosed {

std::optional<std::array<double, 4>> shownRegion(const FieldView& view, const Viewport& viewport) {
  if (!view.snapshot()) return std::nullopt;
  // The image's window corners, through the zoom and pan to texture pixels, then to lattice
  // points; the image also holds the title row and colour bar, so the result is cut to what
  // the scene draws.
  const Eigen::Vector2d a = viewport.windowToTexture(viewport.origin());
  const Eigen::Vector2d b = viewport.windowToTexture(viewport.origin() + viewport.size());
  // Side by side views show the same domain: the one under the middle of what is shown counts.
  const Eigen::Vector2d middle = 0.5 * (a + b);
  const auto under = view.pick(middle.x(), middle.y());
  const int k = under ? under->view : 0;
  const auto p = view.toLattice(k, a.x(), a.y()), q = view.toLattice(k, b.x(), b.y());
  const std::array<double, 4> drawn = view.scene().shownExtent();
  std::array<double, 4> r{std::max(std::min(p[0], q[0]), drawn[0]), std::max(std::min(p[1], q[1]), drawn[1]),
                          std::min(std::max(p[0], q[0]), drawn[2]), std::min(std::max(p[1], q[1]), drawn[3])};
  if (!(r[2] > r[0]) || !(r[3] > r[1])) return std::nullopt;
  return r;
}

void saveViewAsRegion(GuiSession& session, Viewport& viewport) {
  const FieldView* view = session.view();
  const auto r = view ? shownRegion(*view, viewport) : std::nullopt;
  if (!r) {
    session.say("no field shown yet: no region to save");
    return;
  }
  // Case length units: metres with domain.dx (node i at i dx), else nodes.
  const double unit = session.spec().dx > 0 ? session.spec().dx : 1.0;
  char text[256];
  std::snprintf(text, sizeof text, "render.region=[%.10g, %.10g, %.10g, %.10g]", (*r)[0] * unit, (*r)[1] * unit,
                (*r)[2] * unit, (*r)[3] * unit);
  // The scene now draws the region itself, so the window's own zoom starts over.
  if (session.edit(text)) viewport.fit();
}

}  // namespace thermosed
