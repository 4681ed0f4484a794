#pragma once
// A VTK prop that puts a ready-made block of RGBA pixels into the frame during the opaque
// pass: uploaded into a texture of its own and copied 1:1 into the renderer's framebuffer
// with glBlitFramebuffer (no shading, no depth). Drawn first in its renderer, it is the
// field layer that particles, trails and labels then draw over. The pixels come from
// rasterField (field_raster.hpp); this class only moves them.
#include <vtkNew.h>
#include <vtkProp.h>

#include <cstdint>
#include <vector>

#include "render/field_raster.hpp"

class vtkOpenGLFramebufferObject;
class vtkTextureObject;
class vtkWindow;

namespace thermosed {

class FieldPixelsProp : public vtkProp {
 public:
  static FieldPixelsProp* New();
  vtkTypeMacro(FieldPixelsProp, vtkProp);

  // The pixels to draw (rows from the bottom, R, G, B, A bytes each) and where, in window pixels.
  std::vector<std::uint32_t>& pixels() { return pixels_; }
  void place(const PixelRect& rect) {
    rect_ = rect;
    Modified();
  }

  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  vtkTypeBool HasTranslucentPolygonalGeometry() override { return 0; }
  void ReleaseGraphicsResources(vtkWindow* window) override;

 protected:
  FieldPixelsProp();
  ~FieldPixelsProp() override;

 private:
  FieldPixelsProp(const FieldPixelsProp&) = delete;
  void operator=(const FieldPixelsProp&) = delete;

  std::vector<std::uint32_t> pixels_;
  PixelRect rect_;
  vtkTextureObject* texture_ = nullptr;
  vtkOpenGLFramebufferObject* framebuffer_ = nullptr;  // reads from texture_
};

}  // namespace thermosed
