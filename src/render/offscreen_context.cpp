#include "render/offscreen_context.hpp"

#include <GL/osmesa.h>
#include <vtkAutoInit.h>
#include <vtkGenericOpenGLRenderWindow.h>

#include <stdexcept>
#include <string>

#include "render/gl_forward.hpp"

// Registers the OpenGL implementations behind vtkRenderer::New() and friends, and the
// FreeType text renderer. Without this (and without vtk_module_autoinit in CMake)
// VTK hands out abstract base objects that render nothing, silently.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkInteractionStyle);

namespace thermosed {

OffscreenContext::OffscreenContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4, 0) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("frame size must be positive");
  if (!gl::forwardingActive())
    throw std::runtime_error(
        "OpenGL forwarding is not active in this executable: link it against thermosed_core through CMake "
        "(which adds gl_forward.o) with ENABLE_EXPORTS ON; without it OSMesa frames come out empty");
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 8,
                         OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 2,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context_) throw std::runtime_error("OSMesa could not create an OpenGL 3.2 core-profile context");
  makeCurrent();
  description_ = std::string("OpenGL ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
                 reinterpret_cast<const char*>(glGetString(GL_RENDERER));

  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetSize(width, height);
  window_->SetMultiSamples(0);  // llvmpipe multisampling costs more than it gives at this size
  window_->InitializeFromCurrentContext();
  window_->SetIsCurrent(true);
  window_->SetReadyForRendering(true);
  // VTK renders into its own framebuffer and blits into framebuffer 0 on Frame(),
  // which is the OSMesa buffer (BlitToHardware, the default).
}

OffscreenContext::~OffscreenContext() {
  if (window_) {
    makeCurrent();
    // Releases VTK's GL objects while their context still exists.
    window_->Finalize();
    window_ = nullptr;
  }
  if (context_) OSMesaDestroyContext(context_);
}

void OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesaMakeCurrent failed");
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as image files store it
}

void OffscreenContext::render() {
  if (OSMesaGetCurrentContext() != context_) makeCurrent();
  window_->Render();
  glFinish();
}

void OffscreenContext::copyRgb(std::vector<std::uint8_t>& out) const {
  const size_t n = static_cast<size_t>(width_) * height_;
  out.resize(n * 3);
  const std::uint8_t* in = buffer_.data();
  for (size_t i = 0; i < n; ++i) {
    out[3 * i] = in[4 * i];
    out[3 * i + 1] = in[4 * i + 1];
    out[3 * i + 2] = in[4 * i + 2];
  }
}

}  // namespace thermosed
