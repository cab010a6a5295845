#include "osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace lksim {

OsMesaContext::OsMesaContext(int w, int h) : buffer_(static_cast<size_t>(w) * h * 4) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, w, h)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  ctx_ = ctx;
}

OsMesaContext::~OsMesaContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

}  // namespace lksim
