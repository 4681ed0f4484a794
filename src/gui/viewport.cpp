#include "gui/viewport.hpp"

#include <imgui.h>

#include <GL/glew.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace thermosed {

Eigen::Vector2d Viewport::windowToTexture(const Eigen::Vector2d& w) const {
  const double h = 0.5 / zoom_;
  const Eigen::Vector2d f = (w - origin_).cwiseQuotient(size_);  // 0..1 across the image
  return {(cx_ - h + 2 * h * f.x()) * texture_.x(), (cy_ - h + 2 * h * f.y()) * texture_.y()};
}

Eigen::Vector2d Viewport::textureToWindow(const Eigen::Vector2d& t) const {
  const double h = 0.5 / zoom_;
  const Eigen::Vector2d f((t.x() / texture_.x() - cx_ + h) / (2 * h), (t.y() / texture_.y() - cy_ + h) / (2 * h));
  return origin_ + f.cwiseProduct(size_);
}

bool Viewport::contains(const Eigen::Vector2d& w) const {
  const Eigen::Vector2d f = (w - origin_).cwiseQuotient(size_);
  return f.x() >= 0 && f.x() < 1 && f.y() >= 0 && f.y() < 1;
}

std::optional<LatticePick> Viewport::pick(const FieldView& view, const Eigen::Vector2d& w) const {
  if (!contains(w)) return std::nullopt;
  const Eigen::Vector2d t = windowToTexture(w);
  return view.pick(t.x(), t.y());
}

void Viewport::zoomAbout(const Eigen::Vector2d& w, double factor) {
  // The texture point under w stays under it.
  const Eigen::Vector2d before = windowToTexture(w).cwiseQuotient(texture_);
  zoom_ = std::clamp(zoom_ * factor, 1.0, 64.0);
  const Eigen::Vector2d after = windowToTexture(w).cwiseQuotient(texture_);
  const double lim = 0.5 / zoom_;  // keep the crop inside the texture
  cx_ = std::clamp(cx_ + before.x() - after.x(), lim, 1.0 - lim);
  cy_ = std::clamp(cy_ + before.y() - after.y(), lim, 1.0 - lim);
}

void Viewport::blitField(const ImDrawList*, const ImDrawCmd* cmd) {
  const auto* b = static_cast<const Blit*>(cmd->UserCallbackData);
  glDisable(GL_SCISSOR_TEST);  // ImGui's clip rect of the previous command; it sets its own again after
  glBindFramebuffer(GL_READ_FRAMEBUFFER, b->fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(b->src[0], b->src[1], b->src[2], b->src[3], b->dst[0], b->dst[1], b->dst[2], b->dst[3],
                    GL_COLOR_BUFFER_BIT, b->exact ? GL_NEAREST : GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::optional<LatticePick> Viewport::draw(FieldView& view) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(16, static_cast<int>(avail.x)), h = std::max(16, static_cast<int>(avail.y));
  view.resize(w, h);
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  origin_ = {pos.x, pos.y};
  size_ = {double(w), double(h)};
  texture_ = {double(view.width()), double(view.height())};
  const double half = 0.5 / zoom_;
  // A blit and not an ImGui::Image: under Xvfb every pixel of a textured, blended quad is
  // shaded in software (llvmpipe), and the image was a third of each frame's cost (bench gui).
  // GL rows start at the bottom, so the crop's top edge is the larger row.
  ImGuiIO& io = ImGui::GetIO();
  const double sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
  const double fb_h = io.DisplaySize.y * sy;
  blit_.fbo = view.framebuffer();
  blit_.src[0] = static_cast<int>(std::lround((cx_ - half) * view.width()));
  blit_.src[2] = static_cast<int>(std::lround((cx_ + half) * view.width()));
  blit_.src[1] = static_cast<int>(std::lround((1.0 - (cy_ + half)) * view.height()));
  blit_.src[3] = static_cast<int>(std::lround((1.0 - (cy_ - half)) * view.height()));
  blit_.dst[0] = static_cast<int>(std::lround(pos.x * sx));
  blit_.dst[2] = static_cast<int>(std::lround((pos.x + w) * sx));
  blit_.dst[1] = static_cast<int>(std::lround(fb_h - (pos.y + h) * sy));
  blit_.dst[3] = static_cast<int>(std::lround(fb_h - pos.y * sy));
  blit_.exact = zoom_ == 1.0 && blit_.src[2] - blit_.src[0] == blit_.dst[2] - blit_.dst[0] &&
                blit_.src[3] - blit_.src[1] == blit_.dst[3] - blit_.dst[1];
  ImDrawList* list = ImGui::GetWindowDrawList();
  list->AddCallback(&Viewport::blitField, &blit_);
  list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  ImGui::Dummy(ImVec2(float(w), float(h)));  // the item the hover and click tests below refer to
  const bool hovered = ImGui::IsItemHovered();
  const Eigen::Vector2d mouse(io.MousePos.x, io.MousePos.y);
  hovered_ = hovered ? pick(view, mouse) : std::nullopt;
  if (!hovered) return std::nullopt;
  if (io.MouseWheel != 0.0f) zoomAbout(mouse, io.MouseWheel > 0 ? 1.25 : 0.8);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
    cx_ -= io.MouseDelta.x / size_.x() / zoom_;
    cy_ -= io.MouseDelta.y / size_.y() / zoom_;
  }
  const double lim = 0.5 / zoom_;  // keep the crop inside the texture
  cx_ = std::clamp(cx_, lim, 1.0 - lim);
  cy_ = std::clamp(cy_, lim, 1.0 - lim);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) return pick(view, mouse);
  return std::nullopt;
}

}  // namespace thermosed
