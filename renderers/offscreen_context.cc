#include "renderers/offscreen_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmsense {

namespace {

constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

// OSMesa's entry points, loaded the first time a renderer needs them: OSMesa brings Mesa's
// llvmpipe and LLVM (about 45 MB resident), which commands that never render should not carry.
// RTLD_GLOBAL lets MuJoCo's own GL loader find the GL functions, as if linked.
struct OsMesaApi {
  void* library = nullptr;
  decltype(&OSMesaCreateContextExt) create = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&glGetString) get_string = nullptr;
  decltype(&glReadPixels) read_pixels = nullptr;
  decltype(&glPixelStorei) pixel_store = nullptr;
};

const OsMesaApi& OsMesa() {
  static OsMesaApi api;
  static std::once_flag once;
  static std::string error;
  std::call_once(once, [] {
    void* library = api.library = dlopen(kOsMesaLibrary, RTLD_NOW | RTLD_GLOBAL);
    if (!library) {
      error = std::string("cannot load ") + kOsMesaLibrary +
              " (is libosmesa6 installed?): " + dlerror();
      return;
    }
    // the functions the context uses
    api.create = reinterpret_cast<decltype(api.create)>(dlsym(library, "OSMesaCreateContextExt"));
    api.destroy = reinterpret_cast<decltype(api.destroy)>(dlsym(library, "OSMesaDestroyContext"));
    api.make_current =
        reinterpret_cast<decltype(api.make_current)>(dlsym(library, "OSMesaMakeCurrent"));
    api.get_string = reinterpret_cast<decltype(api.get_string)>(dlsym(library, "glGetString"));
    api.read_pixels = reinterpret_cast<decltype(api.read_pixels)>(dlsym(library, "glReadPixels"));
    api.pixel_store = reinterpret_cast<decltype(api.pixel_store)>(dlsym(library, "glPixelStorei"));
    if (!api.create || !api.destroy || !api.make_current || !api.get_string || !api.read_pixels ||
        !api.pixel_store)
      error = std::string(kOsMesaLibrary) + " lacks an OSMesa or GL entry point";
  });
  if (!error.empty()) throw std::runtime_error(error);
  return api;
}

}  // namespace

void* GlFunction(const char* name) {
  void* function = dlsym(OsMesa().library, name);  // OsMesa() loads the library, or throws
  if (!function) throw std::runtime_error(std::string(kOsMesaLibrary) + " lacks " + name);
  return function;
}

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // the window buffer OSMesa draws into (RGBA)
  int width = 0, height = 0;
};

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  // RGBA colour, 24-bit depth, 8-bit stencil, no accumulation buffer, no sharing
  impl_->context = OsMesa().create(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->context)
    throw std::runtime_error(
        "cannot create an OSMesa off-screen OpenGL context (is libosmesa6 installed?)");
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.resize(static_cast<size_t>(width) * height * 4);
  MakeCurrent();
}

OffscreenContext::~OffscreenContext() {
  if (impl_->context) OsMesa().destroy(impl_->context);
}

void OffscreenContext::MakeCurrent() {
  if (!OsMesa().make_current(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                             impl_->height))
    throw std::runtime_error("cannot make the OSMesa context current (" +
                             std::to_string(impl_->width) + "x" + std::to_string(impl_->height) +
                             ")");
}

void OffscreenContext::ReadRgba(int width, int height, unsigned char* rgba) const {
  // rows of 4-byte pixels, packed
  OsMesa().pixel_store(GL_PACK_ALIGNMENT, 4);
  OsMesa().read_pixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

const char* OffscreenContext::RendererName() const {
  const GLubyte* name = OsMesa().get_string(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "unknown";
}

}  // namespace swarmsense
