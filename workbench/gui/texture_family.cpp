#include "gui/texture_family.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>

#include "measure/image_error.h"
#include "texture/registry.h"

namespace cgw::gui {
namespace {

// Prepared experiments (visibility, textures, truth) kept: one per scene version.
constexpr std::size_t kPreparedCacheSize = 4;
// A pixel counts as differing from the truth beyond one 8-bit step (as image_error's
// within_one_step).
constexpr float kOneStep = 1.0f / 255.0f;

std::uint32_t packed(const Rgb8& c) {
  return (std::uint32_t(c.r) << 16) | (std::uint32_t(c.g) << 8) | std::uint32_t(c.b);
}

bool has_textured_polygon(const Scene& scene) {
  return std::any_of(scene.polygons.begin(), scene.polygons.end(),
                     [&](const Polygon& p) { return p.texture >= 0; });
}

class TextureFamily final : public PaneFamily {
 public:
  std::string name() const override { return "texture"; }

  std::vector<AlgorithmEntry> algorithms() const override {
    std::vector<AlgorithmEntry> out;
    for (const TextureFilterInfo& info : TextureFilterRegistry::instance().all()) {
      out.push_back({info.name, info.summary, info.options, false});
    }
    return out;
  }

  std::shared_ptr<const PaneOutput> run(const Scene& scene, const PaneRequest& request,
                                        const std::atomic<bool>& cancel) const override {
    const TextureFilterInfo& info = TextureFilterRegistry::instance().get(request.algorithm);
    const OptionValues options = resolve_options(info.name, info.options, request.options);
    const std::string label = pane_label(info.name, options, info.options);
    if (!has_textured_polygon(scene)) return failed_output(label, kNoTexturesMessage);
    std::shared_ptr<const TextureExperiment> prepared = prepared_for(request.scene_version, scene);
    if (cancel) return nullptr;
    auto out = std::make_shared<TextureOutput>();
    out->label = label;
    out->result = run_texture_choice(scene, *prepared, {info.name, options, label}, std::max(request.repeat, 1));
    out->prepared = std::move(prepared);
    fill_views(*out);
    return out;
  }

 private:
  std::shared_ptr<const TextureExperiment> prepared_for(std::uint64_t version, const Scene& scene) const {
    {
      const std::lock_guard lock(mutex_);
      const auto it = prepared_.find(version);
      if (it != prepared_.end() && it->second->truth.width == scene.image.width &&
          it->second->truth.height == scene.image.height) {
        return it->second;
      }
    }
    auto e = std::make_shared<const TextureExperiment>(prepare_texture_experiment(scene));
    const std::lock_guard lock(mutex_);
    if (prepared_.size() >= kPreparedCacheSize) prepared_.clear();
    prepared_[version] = e;
    return e;
  }

  static void fill_views(TextureOutput& out) {
    const TexturedFrame& f = out.result.frame;
    const TexturedFrame& truth = out.prepared->truth;
    out.width = f.width;
    out.height = f.height;
    out.image = encode_srgb(f.color, f.width, f.height);
    out.layers.push_back({"texel fetches", f.fetches});
    out.layers.push_back({"level of detail (tenths, +1)", lod_codes(f)});
    out.reference = "truth: " + out.prepared->truth_label();
    out.error = pixel_errors(f.color, truth.color);
    std::uint64_t differing = 0, textured = 0;
    for (std::size_t k = 0; k < out.error.size(); ++k) {
      if (!truth.textured[k]) {
        out.error[k] = 0.0f;
        continue;
      }
      ++textured;
      differing += out.error[k] > kOneStep;
    }
    out.error_meaning = "largest sRGB channel |filter - truth|";
    out.pixels_differing = differing;
    out.fraction_differing = textured > 0 ? static_cast<double>(differing) / static_cast<double>(textured) : 0.0;
    for (const Rgb8& c : out.image.pixels) out.identity.push_back(packed(c));
    out.time = out.result.time;
    out.counters = f.counters;
    const ImageError& e = out.result.error;
    out.counters.set("texture/ns_per_sample", out.result.ns_per_sample);
    out.counters.set("error/rmse", e.rmse);
    out.counters.set("error/psnr_db", e.psnr_db);
    out.counters.set("error/ssim", e.ssim);
    out.counters.set("error/max", e.max_error);
  }

  mutable std::mutex mutex_;
  mutable std::map<std::uint64_t, std::shared_ptr<const TextureExperiment>> prepared_;
};

std::string rgb_line(const char* what, const Rgb8& c) {
  char text[64];
  std::snprintf(text, sizeof text, "%s %u %u %u", what, unsigned(c.r), unsigned(c.g), unsigned(c.b));
  return text;
}

}  // namespace

std::vector<std::string> TextureOutput::probe(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height || !prepared) return {};
  const TexturedFrame& f = result.frame;
  const std::size_t at = f.index(x, y);
  std::vector<std::string> lines;
  lines.push_back(f.textured[at] ? "textured" : "not textured");
  lines.push_back(rgb_line("sRGB", image.pixels[at]));
  lines.push_back(rgb_line("truth", linear_to_srgb8(prepared->truth.color[at])));
  lines.push_back("texel fetches " + std::to_string(f.fetches[at]));
  char text[64];
  std::snprintf(text, sizeof text, "lod %.2f  error %.4f", static_cast<double>(f.lod[at]),
                static_cast<double>(error[at]));
  lines.push_back(text);
  return lines;
}

const PaneFamily& texture_family() {
  static const TextureFamily family;
  return family;
}

}  // namespace cgw::gui
