#include "transparency/transparency_method.h"

namespace cgw {

template <>
TransparencyRegistry& TransparencyRegistry::instance() {
  static TransparencyRegistry registry = [] {
    TransparencyRegistry r("transparency model");
    // One line per model.
    r.add(opaque_transparency_info());
    r.add(interpolated_transparency_info());
    r.add(filtered_transparency_info());
    return r;
  }();
  return registry;
}

std::string_view to_string(LayerOrder order) {
  switch (order) {
    case LayerOrder::a_buffer:
      return "a-buffer";
    case LayerOrder::depth_peeling:
      return "depth-peeling";
    case LayerOrder::painter:
      return "painter";
    case LayerOrder::depth_sorted:
      return "depth-sorted";
  }
  return "?";
}

OptionSpec alpha_test_option() {
  return {"alpha-test",
          "discard a textured polygon's fragment where its texel's alpha is below this, before the "
          "depth test "
          "(cut-outs); 0: off (0..1)",
          "0",
          {}};
}

std::vector<OptionSpec> layer_options() {
  return {
      {"order",
       "how a pixel's layers are found: a-buffer (every fragment sorted by depth: the reference), "
       "depth-peeling (z-buffer passes), painter (its order, cycles split), depth-sorted (whole "
       "polygons by farthest depth)",
       "a-buffer",
       {"a-buffer", "depth-peeling", "painter", "depth-sorted"}},
      {"max-layers", "layers kept per pixel (depth-peeling: passes), 1..256", "16", {}},
      {"clamp",
       "end: composite in float, clamp once on display; each: clamp every layer and blend to [0,1] "
       "as a "
       "fixed-point colour buffer does (GL's)",
       "end",
       {"end", "each"}},
      alpha_test_option()};
}

TransparencySettings layer_settings(const std::string& owner, const OptionValues& values,
                                    std::shared_ptr<const TransparencyBlend> blend) {
  TransparencySettings s;
  s.blend = std::move(blend);
  const std::string& order = values.at("order");
  s.order = order == "depth-peeling"  ? LayerOrder::depth_peeling
            : order == "painter"      ? LayerOrder::painter
            : order == "depth-sorted" ? LayerOrder::depth_sorted
                                      : LayerOrder::a_buffer;
  s.max_layers = int(whole_number_option(owner, values, "max-layers", 1, kMaxTransparentLayers));
  s.clamp_each = values.at("clamp") == "each";
  s.alpha_cutoff = number_option(owner, values, "alpha-test", 0.0, 1.0);
  return s;
}

}  // namespace cgw
