#pragma once
// "Save view as region": the part of the domain the window shows now (the scene's region
// cropped further by the window's zoom and pan) becomes the case's render.region, an edit
// like any other, so that "Save case" writes it and headless frames zoom on it too.
#include <array>
#include <optional>

#include "gui/gui_session.hpp"
#include "gui/viewport.hpp"

namespace thermosed {

// The domain part shown, {x0, y0, x1, y1} in lattice units, in the view under the middle of
// the image (view 0 when that is none), or none before the first snapshot.
std::optional<std::array<double, 4>> shownRegion(const FieldView& view, const Viewport& viewport);

// Edits render.region to shownRegion (case length units) and fits the window's view to it.
void saveViewAsRegion(GuiSession& session, Viewport& viewport);

}  // namespace thermosed
