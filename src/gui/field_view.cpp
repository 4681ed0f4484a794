#include "gui/field_view.hpp"

#include <GL/glew.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>

#include <chrono>

namespace thermosed {

FieldView::FieldView(int width, int height, SceneOptions options)
    : width_(width), height_(height), options_(std::move(options)) {
  options_.validate();
  makeTarget();
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetSize(width_, height_);
  window_->SetMultiSamples(0);
  window_->SetFrameBlitModeToBlitToCurrent();
  window_->InitializeFromCurrentContext();
  window_->SetIsCurrent(true);
  window_->SetReadyForRendering(true);
  scene_ = std::make_unique<ScenePipeline>(window_, options_);
}

FieldView::~FieldView() {
  scene_.reset();
  window_->Finalize();
  window_ = nullptr;
  freeTarget();
}

void FieldView::makeTarget() {
  glGenFramebuffers(1, &fbo_);
  glGenTextures(1, &color_);
  glBindTexture(GL_TEXTURE_2D, color_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FieldView::freeTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &color_);
  glDeleteRenderbuffers(1, &depth_);
  fbo_ = color_ = depth_ = 0;
}

void FieldView::draw(std::shared_ptr<const Snapshot> snapshot) {
  snapshot_ = std::move(snapshot);
  redraw();
}

void FieldView::redraw() {
  if (!snapshot_) return;
  const auto t0 = std::chrono::steady_clock::now();
  scene_->update(*snapshot_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  // ImGui changed the GL state since VTK's last frame: VTK's cache must forget it, and
  // ImGui gets its state back after.
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  window_->Render();
  state->Pop();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  last_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void FieldView::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width, height_ = height;
  freeTarget();
  makeTarget();
  window_->SetSize(width_, height_);
  redraw();
}

void FieldView::setOptions(SceneOptions options) {
  options.validate();
  options_ = std::move(options);
  scene_.reset();
  scene_ = std::make_unique<ScenePipeline>(window_, options_);
  redraw();
}

std::array<double, 2> FieldView::toLattice(int view, double px, double py) const {
  // The view maps lattice to pixels affinely: two points give its scale and offset.
  const auto p0 = scene_->latticeToPixel(view, 0, 0), p1 = scene_->latticeToPixel(view, 1, 1);
  return {(px - p0[0]) / (p1[0] - p0[0]), (py - p0[1]) / (p1[1] - p0[1])};
}

std::optional<LatticePick> FieldView::pick(double px, double py) const {
  if (!snapshot_) return std::nullopt;
  for (int k = 0; k < scene_->viewCount(); ++k) {
    // A view not laid out yet maps every point to one pixel: x, y come out infinite or NaN
    // and fail the test below.
    const auto [x, y] = toLattice(k, px, py);
    if (x >= -0.5 && x <= snapshot_->nx - 0.5 && y >= -0.5 && y <= snapshot_->ny - 0.5) return LatticePick{k, x, y};
  }
  return std::nullopt;
}

}  // namespace thermosed
