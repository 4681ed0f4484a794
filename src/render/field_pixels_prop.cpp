#include "render/field_pixels_prop.hpp"

#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkTextureObject.h>
#include <vtkViewport.h>
#include <vtk_glew.h>

namespace thermosed {

vtkStandardNewMacro(FieldPixelsProp);

FieldPixelsProp::FieldPixelsProp() = default;

FieldPixelsProp::~FieldPixelsProp() {
  if (framebuffer_) framebuffer_->Delete();
  if (texture_) texture_->Delete();
}

void FieldPixelsProp::ReleaseGraphicsResources(vtkWindow* window) {
  if (framebuffer_) framebuffer_->ReleaseGraphicsResources(window);
  if (texture_) texture_->ReleaseGraphicsResources(window);
}

int FieldPixelsProp::RenderOpaqueGeometry(vtkViewport* viewport) {
  if (!GetVisibility() || rect_.width <= 0 || rect_.height <= 0) return 0;
  if (pixels_.size() < static_cast<size_t>(rect_.width) * rect_.height) return 0;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(viewport->GetVTKWindow());
  if (!window) return 0;
  if (!texture_) {
    texture_ = vtkTextureObject::New();
    framebuffer_ = vtkOpenGLFramebufferObject::New();
  }
  texture_->SetContext(window);
  const bool new_storage = static_cast<int>(texture_->GetWidth()) != rect_.width ||
                           static_cast<int>(texture_->GetHeight()) != rect_.height || !texture_->GetHandle();
  if (new_storage) {
    texture_->SetMinificationFilter(vtkTextureObject::Nearest);
    texture_->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture_->Create2DFromRaw(rect_.width, rect_.height, 4, VTK_UNSIGNED_CHAR, pixels_.data());
  } else {
    // Same size as last frame: refill the storage in place (a new glTexImage2D reallocated
    // 1.4 MB per view and frame on llvmpipe).
    texture_->Activate();  // a texture unit of VTK's, so its bookkeeping stays right
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, rect_.width, rect_.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
    texture_->Deactivate();
  }

  vtkOpenGLState* state = window->GetState();
  state->PushReadFramebufferBinding();
  framebuffer_->SetContext(window);
  framebuffer_->Bind(GL_READ_FRAMEBUFFER);
  if (new_storage) framebuffer_->AddColorAttachment(0, texture_);
  framebuffer_->ActivateReadBuffer(0);
  // Extents are {x0, x1, y0, y1}, the upper bounds exclusive, as glBlitFramebuffer takes them.
  const int source[4] = {0, rect_.width, 0, rect_.height};
  const int target[4] = {rect_.x, rect_.x + rect_.width, rect_.y, rect_.y + rect_.height};
  vtkOpenGLFramebufferObject::Blit(source, target, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopReadFramebufferBinding();
  return 1;
}

}  // namespace thermosed
