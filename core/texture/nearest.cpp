// nearest: the texel whose square contains the sample point, level 0 only (course ch. 8,
// "nearest-neighbour filtering"; OpenGL NEAREST).
#include "texture/registry.h"

namespace cgw {
namespace {

class Nearest final : public TextureFilter {
 public:
  explicit Nearest(const Texture& t) : texture_(t) {}
  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    ++c.probes;
    return sample_nearest(texture_.base(), texture_.sampling, f.uv, c.fetches);
  }
  void sample_run(const FootprintRun& footprints, RunResults& out) const override {
    sample_level_run(texture_.base(), texture_.sampling, LevelLookup::nearest, footprints, out);
  }
  std::size_t memory_bytes() const override { return texture_.base().bytes(); }

 private:
  const Texture& texture_;
};

}  // namespace

TextureFilterInfo nearest_info() {
  return {
      .name = "nearest",
      .summary = "nearest texel of the base level (OpenGL NEAREST); no mip-maps",
      .create = [](const OptionValues&, const Texture& t) { return std::make_unique<Nearest>(t); }};
}

}  // namespace cgw
