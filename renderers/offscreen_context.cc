#include "renderers/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace swarmsense {

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // the window buffer OSMesa draws into (RGBA)
  int width = 0, height = 0;
};

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  // RGBA colour, 24-bit depth, 8-bit stencil, no accumulation buffer, no sharing
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->context)
    throw std::runtime_error(
        "cannot create an OSMesa off-screen OpenGL context (is libosmesa6 installed?)");
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.resize(static_cast<size_t>(width) * height * 4);
  MakeCurrent();
}

OffscreenContext::~OffscreenContext() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

void OffscreenContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                         impl_->height))
    throw std::runtime_error("cannot make the OSMesa context current (" +
                             std::to_string(impl_->width) + "x" + std::to_string(impl_->height) +
                             ")");
}

const char* OffscreenContext::RendererName() const {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "unknown";
}

}  // namespace swarmsense
