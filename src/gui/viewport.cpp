#include "gui/viewport.hpp"

#include <imgui.h>

#include <algorithm>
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

std::optional<LatticePick> Viewport::draw(FieldView& view) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(16, static_cast<int>(avail.x)), h = std::max(16, static_cast<int>(avail.y));
  view.resize(w, h);
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  origin_ = {pos.x, pos.y};
  size_ = {double(w), double(h)};
  texture_ = {double(view.width()), double(view.height())};
  const double half = 0.5 / zoom_;
  // GL textures start at the bottom row: v is flipped.
  const ImVec2 uv0(float(cx_ - half), float(1.0 - (cy_ - half))), uv1(float(cx_ + half), float(1.0 - (cy_ + half)));
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(view.texture())), ImVec2(float(w), float(h)),
               uv0, uv1);
  const bool hovered = ImGui::IsItemHovered();
  ImGuiIO& io = ImGui::GetIO();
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
