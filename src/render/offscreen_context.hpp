#pragma once
// A headless OpenGL 3.2+ core-profile context (OSMesa, llvmpipe) with a VTK render
// window on it. Frames are read back from VTK's own framebuffer into a plain RGBA buffer
// in memory (OpenGL's row order, bottom row first).
// One thread only: create, render and destroy it on the thread that draws.
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

struct osmesa_context;

namespace thermosed {

class OffscreenContext {
 public:
  // Throws std::runtime_error when OSMesa cannot give a core-profile 3.2+ context or
  // when the GL forwarding layer is not linked into this executable (gl_forward.hpp).
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes the context current on the calling thread (it stays current until destroyed).
  void makeCurrent();
  // Renders the window's renderers and reads the pixels back (pixel(), copyRgb()).
  void render();

  vtkGenericOpenGLRenderWindow* window() const { return window_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA8 of the pixel in column x, row y counted from the top of the image.
  const std::uint8_t* pixel(int x, int y) const {
    return pixels_.data() + 4 * (static_cast<size_t>(height_ - 1 - y) * width_ + x);
  }
  // The frame as tightly packed RGB8, row 0 at the top (what PNG and ffmpeg want).
  void copyRgb(std::vector<std::uint8_t>& out) const;
  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM ...)", for logs and bench reports.
  const char* glDescription() const { return description_.c_str(); }

 private:
  int width_, height_;
  std::vector<std::uint8_t> osmesa_buffer_;  // OSMesa's default framebuffer: VTK does not draw into it
  std::vector<std::uint8_t> pixels_;         // the last frame, bottom row first
  osmesa_context* context_ = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  std::string description_;
};

}  // namespace thermosed
