// bilinear: the four texels around the sample point weighted by distance, level 0 only
// (course ch. 8, "bilinear interpolation"; OpenGL LINEAR).
#include "texture/registry.h"

namespace cgw {
namespace {

class Bilinear final : public TextureFilter {
 public:
  explicit Bilinear(const Texture& t) : texture_(t) {}
  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    ++c.probes;
    return sample_bilinear(texture_.base(), texture_.sampling, f.uv, c.fetches);
  }
  void sample_run(const FootprintRun& footprints, RunResults& out) const override {
    sample_level_run(texture_.base(), texture_.sampling, LevelLookup::bilinear, footprints, out);
  }
  std::size_t memory_bytes() const override { return texture_.base().bytes(); }

 private:
  const Texture& texture_;
};

}  // namespace

TextureFilterInfo bilinear_info() {
  return {.name = "bilinear",
          .summary = "bilinear interpolation of the base level (OpenGL LINEAR); no mip-maps",
          .create = [](const OptionValues&, const Texture& t) {
            return std::make_unique<Bilinear>(t);
          }};
}

}  // namespace cgw
