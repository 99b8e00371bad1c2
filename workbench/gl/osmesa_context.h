// An off-screen OpenGL context (Mesa's OSMesa, software llvmpipe): no display needed.
#pragma once

#include <cstdint>
#include <vector>

namespace cgw::gl {

class OsMesaContext {
 public:
  // RGBA8 colour and a 24-bit depth buffer of the given size. Throws std::runtime_error.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current();
  int width() const { return width_; }
  int height() const { return height_; }
  // Row 0 is the bottom row in GL's convention (OSMESA_Y_UP).
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so GL headers stay in the .cpp
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> rgba_;
};

// Sets LP_NUM_THREADS (llvmpipe's rasteriser threads) unless the user already did; takes effect
// for contexts created afterwards in this process.
void set_llvmpipe_threads(int threads);

}  // namespace cgw::gl
