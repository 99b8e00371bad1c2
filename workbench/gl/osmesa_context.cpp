#include "gl/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace cgw::gl {

constexpr int kDepthBits = 24;
constexpr int kStencilBits = 8;  // counts fragments per pixel (depth complexity up to 255)

OsMesaContext::OsMesaContext(int width, int height)
    : width_(width), height_(height), rgba_(std::size_t(width) * std::size_t(height) * 4) {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, kDepthBits, kStencilBits, 0, nullptr);
  if (context_ == nullptr)
    throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
  make_current();
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), rgba_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw std::runtime_error("OSMesa: cannot make the context current at " +
                             std::to_string(width_) + "x" + std::to_string(height_));
  }
}

void set_llvmpipe_threads(int threads) {
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), /*overwrite=*/0);
}

}  // namespace cgw::gl
