// An off-screen OpenGL context for MuJoCo's renderer, with no display, GPU or X server.
//
// OSMesa (Mesa's software rasterizer) renders into memory. The context is current on the
// thread that created it; MakeCurrent() makes it current again (each renderer owns one, so
// several can live in one process). libEGL is never loaded: with it in the process, MuJoCo's
// GL loader picks EGL and mjr_makeContext fails.
#pragma once

#include <memory>

namespace swarmsense {

// The OpenGL function `name` of the OSMesa library (loading it on first use); throws
// std::runtime_error when the library or the function is missing.
void* GlFunction(const char* name);

class OffscreenContext {
 public:
  // A context with an RGBA colour buffer of `width` x `height` pixels and a 24-bit depth
  // buffer, made current. Throws std::runtime_error when OSMesa cannot create it.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes the context current on the calling thread.
  void MakeCurrent();

  // Reads the `width` x `height` pixels of the bound read framebuffer (bottom row first) as
  // RGBA into `rgba` (4 * width * height bytes): the buffer's own layout, which OSMesa copies
  // without converting each pixel as it does for RGB.
  void ReadRgba(int width, int height, unsigned char* rgba) const;

  // The GL renderer's name, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const char* RendererName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsense
