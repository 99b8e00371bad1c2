#include <algorithm>
#include "gui/visibility_family.h"

#include <cmath>
#include <map>
#include <mutex>

#include "gui/visibility_output.h"
#include "measure/id_difference.h"
#include "shading/flat_color.h"
#include "visibility/registry.h"
#include "visibility/run.h"

namespace cgw::gui {
namespace {

// A pixel whose id differs but whose depth happens to equal the reference's still shows.
constexpr float kMinVisibleError = 1e-7f;
// Reference frames kept: one per scene version (linked panes share one).
constexpr std::size_t kReferenceCacheSize = 8;

class VisibilityFamily final : public PaneFamily {
 public:
  std::string name() const override { return "visibility"; }

  std::vector<AlgorithmEntry> algorithms() const override {
    std::vector<AlgorithmEntry> out;
    for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
      out.push_back({info.name, info.summary, info.options, info.is_reference});
    }
    return out;
  }

  std::shared_ptr<const PaneOutput> run(const Scene& scene, const PaneRequest& request,
                                        const std::atomic<bool>& cancel) const override {
    const VisibilityRegistry& registry = VisibilityRegistry::instance();
    const VisibilityAlgorithmInfo& info = registry.get(request.algorithm);
    auto screen = std::make_shared<const ScreenScene>(build_screen_scene(scene));
    VisibilityRun timed = run_visibility(info, request.options, *screen, request.repeat);
    auto out = std::make_shared<VisibilityOutput>();
    out->label = pane_label(info.name, timed.options, info.options);
    out->time = timed.time;
    out->counters = timed.frame.counters;
    if (cancel) return nullptr;
    // Recording costs time, so the steps come from a run of their own, not the timed ones.
    if (request.record_trace) {
      Trace trace(request.trace_limit);
      run_visibility(info, request.options, *screen, 1, &trace);
      out->trace = std::move(trace);
    }
    if (cancel) return nullptr;
    const bool is_reference = info.is_reference && out->label == info.name;
    out->reference = registry.reference().name;
    out->reference_frame = is_reference ? std::make_shared<const VisibilityFrame>(timed.frame)
                                        : reference_for(request.scene_version, *screen);
    out->frame = std::move(timed.frame);
    out->screen = std::move(screen);
    fill_views(*out, scene);
    return out;
  }

 private:
  std::shared_ptr<const VisibilityFrame> reference_for(std::uint64_t version,
                                                       const ScreenScene& screen) const {
    {
      const std::lock_guard lock(mutex_);
      const auto it = references_.find(version);
      if (it != references_.end() && it->second->width == screen.width() && it->second->height == screen.height()) {
        return it->second;
      }
    }
    auto frame = std::make_shared<const VisibilityFrame>(
        run_visibility(VisibilityRegistry::instance().reference(), {}, screen).frame);
    const std::lock_guard lock(mutex_);
    if (references_.size() >= kReferenceCacheSize) references_.clear();
    references_[version] = frame;
    return frame;
  }

  static void fill_views(VisibilityOutput& out, const Scene& scene) {
    const VisibilityFrame& f = out.frame;
    out.width = f.width;
    out.height = f.height;
    out.image = shade_flat(f, scene);
    for (const Polygon& p : scene.polygons) {
      out.polygon_colors.push_back(linear_to_srgb8(p.color));
      out.polygon_names.push_back(p.name.empty() ? p.origin : p.name);
    }
    out.layers.push_back({"depth complexity", f.depth_complexity});
    for (const PixelCounterImage& counter : f.pixel_counters) {  // kd-tree nodes visited...
      std::string name = counter.name;
      std::replace(name.begin(), name.end(), '_', ' ');
      out.layers.push_back({name, counter.values});
    }
    if (out.trace) {
      for (PixelLayer& layer : layers_from_trace(*out.trace, f.width, f.height)) {
        out.layers.push_back(std::move(layer));
      }
      out.row_steps = scanline_steps_by_row(*out.trace, f.height);
    }
    const IdDifference difference = compare_ids(f, *out.reference_frame);
    out.pixels_differing = difference.pixels_differing;
    out.fraction_differing = difference.fraction;
    out.error.assign(f.pixel_count(), 0.0f);
    for (std::size_t k = 0; k < difference.mask.size(); ++k) {
      if (difference.mask[k] == 0) continue;
      out.error[k] = std::max(std::abs(f.depth[k] - out.reference_frame->depth[k]), kMinVisibleError);
    }
    out.error_meaning = "|depth - " + out.reference + " depth| where the id differs";
    out.identity.assign(f.ids.begin(), f.ids.end());
  }

  mutable std::mutex mutex_;
  mutable std::map<std::uint64_t, std::shared_ptr<const VisibilityFrame>> references_;
};

}  // namespace

const PaneFamily& visibility_family() {
  static const VisibilityFamily family;
  return family;
}

}  // namespace cgw::gui
