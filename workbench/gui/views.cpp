#include "gui/views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "color/channel_image.h"
#include "measure/visualize.h"

namespace cgw::gui {
namespace {

constexpr double kErrorRampStart = 0.25;  // the ramp's dark blue, still visible on the dimmed image
constexpr int kDimDivisor = 4;
constexpr double kOneStep = 1.0 / 255.0;
constexpr double kMinSignedScale = 4.0 / 255.0;  // a signed map's full scale: at least 4 steps

std::uint8_t dim(std::uint8_t v) { return static_cast<std::uint8_t>(v / kDimDivisor); }

View heat_view(const PaneOutput& out, const ViewRequest& request) {
  const PixelLayer* layer = find_layer(out, request.layer);
  std::string note;
  if (layer == nullptr) {  // this algorithm lacks the counter asked for: show its first one
    layer = find_layer(out, "");
    note = "(no " + request.layer + " here) ";
  }
  if (layer == nullptr)
    return {Image8(out.width, out.height), "no per-pixel counters", 0, std::nullopt};
  const std::uint32_t max = layer == find_layer(out, request.layer) && request.heat_max != 0
                                ? request.heat_max
                                : layer_max(out, layer->name);
  return {heat_map(layer->values, out.width, out.height, max, layer->axis.log),
          note + layer->name + ": black 0, white " + std::to_string(std::max(max, 1u)) +
              (layer->axis.log ? " (log scale)" : ""),
          0, heat_color_bar(layer->name, max, layer->axis)};
}

bool is_texture_pane(const PaneOutput& out) {
  return out.texture_truth != nullptr && out.signed_error.size() == out.image.pixels.size();
}

double threshold_of(const ViewRequest& request) { return request.threshold_steps * kOneStep; }

std::string threshold_note(const ViewRequest& request) {
  return request.threshold_steps > 0
             ? " beyond " + std::to_string(request.threshold_steps) + " step(s)"
             : "";
}

// Texture panes: the filter's luma minus the truth's, signed; one scale for all panes.
View signed_error_view(const PaneOutput& out, const ViewRequest& request) {
  float largest = request.error_max > 0.0f ? request.error_max : error_max(out);
  const double full =
      round_full_scale(std::min(double(largest), kSignedErrorFullScale), kMinSignedScale);
  const double threshold = threshold_of(request);
  const std::vector<std::uint8_t>& textured = out.texture_truth->truth.textured;
  std::uint64_t marked = 0;
  for (std::size_t k = 0; k < out.signed_error.size(); ++k)
    marked += textured[k] && beyond_threshold(out.signed_error[k], threshold);
  return {signed_error_map(out.signed_error, full, threshold, out.image, textured),
          "luma: filter - " + out.reference + threshold_note(request) + ": " +
              std::to_string(marked) + " px",
          marked, diverging_color_bar("luma: filter - truth (sRGB 0..1; red brighter)", full)};
}

// Texture panes: this pane's luma minus the other's, signed.
View signed_diff_view(const PaneOutput& out, const PaneOutput& other, const ViewRequest& request) {
  const std::vector<float> d = signed_luma_differences(out.image, other.image);
  const std::vector<std::uint8_t>& textured = out.texture_truth->truth.textured;
  const double threshold = threshold_of(request);
  float largest = 0.0f;
  std::uint64_t marked = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    largest = std::max(largest, std::abs(d[k]));
    marked += textured[k] && beyond_threshold(d[k], threshold);
  }
  const double full = round_full_scale(largest, kMinSignedScale);
  return {signed_error_map(d, full, threshold, out.image, textured),
          "luma: this - " + other.label + threshold_note(request) + ": " + std::to_string(marked) +
              " px",
          marked,
          diverging_color_bar(
              "luma: this - " + short_label(other.label) + " (sRGB 0..1; red brighter)", full)};
}

View error_view(const PaneOutput& out, const ViewRequest& request) {
  if (is_texture_pane(out)) return signed_error_view(out, request);
  float max = request.error_max > 0.0f ? request.error_max : error_max(out);
  if (max <= 0.0f) max = 1.0f;  // no error anywhere: nothing to scale
  // The pane's own image, dark, so one sees where the errors are; each error on the heat ramp,
  // starting above black so that the smallest one still shows.
  Image8 image(out.width, out.height);
  for (std::size_t k = 0; k < image.pixels.size(); ++k) {
    const float e = out.error[k];
    if (e > 0.0f) {
      image.pixels[k] =
          heat_color(kErrorRampStart + (1.0 - kErrorRampStart) * std::min(e / max, 1.0f));
    } else {
      const Rgb8 p = out.image.pixels[k];
      image.pixels[k] = {dim(p.r), dim(p.g), dim(p.b)};
    }
  }
  char scale[32];
  std::snprintf(scale, sizeof scale, "%.3g", static_cast<double>(max));
  return {
      std::move(image),
      out.error_meaning + " (white " + scale + "): " + std::to_string(out.pixels_differing) + " px",
      out.pixels_differing, ramp_color_bar(out.error_meaning, max, kErrorRampStart)};
}

View diff_view(const PaneOutput& out, const ViewRequest& request) {
  const PaneOutput* other = request.other;
  if (other == nullptr || !other->failure.empty())
    return {Image8(out.width, out.height), "no other pane to compare with", 0, std::nullopt};
  if (other->width != out.width || other->height != out.height ||
      other->identity.size() != out.identity.size()) {
    return {Image8(out.width, out.height), "sizes differ: cannot compare", 0, std::nullopt};
  }
  if (is_texture_pane(out)) return signed_diff_view(out, *other, request);
  std::vector<std::uint8_t> mask(out.identity.size(), 0);
  std::uint64_t differing = 0;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    mask[k] = out.identity[k] != other->identity[k];
    differing += mask[k];
  }
  return {difference_image(out.image, mask),
          "magenta: differs from " + other->label + " (" + std::to_string(differing) + " px)",
          differing, std::nullopt};
}

}  // namespace

std::string_view to_string(ViewMode mode) {
  switch (mode) {
    case ViewMode::image:
      return "image";
    case ViewMode::heat:
      return "heat";
    case ViewMode::error:
      return "error";
    case ViewMode::diff:
      return "diff";
    case ViewMode::channels:
      return "channels";
  }
  return "image";
}

std::optional<ViewMode> view_mode_from_string(std::string_view name) {
  for (ViewMode m : kViewModes) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

// One set of names: a layer is asked for by its name as the window shows it ("nodes visited") or
// as the counters spell it ("nodes_visited").
bool same_layer_name(const std::string& shown, const std::string& asked) {
  if (shown.size() != asked.size()) return false;
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const char a = asked[k] == '_' ? ' ' : asked[k];
    if (shown[k] != a) return false;
  }
  return true;
}

const PixelLayer* find_layer(const PaneOutput& out, const std::string& layer) {
  if (out.layers.empty()) return nullptr;
  if (layer.empty()) return &out.layers.front();
  for (const PixelLayer& l : out.layers) {
    if (same_layer_name(l.name, layer)) return &l;
  }
  return nullptr;
}

std::uint32_t layer_max(const PaneOutput& out, const std::string& layer) {
  const PixelLayer* l = find_layer(out, layer);
  if (l == nullptr || l->values.empty()) return 0;
  return *std::max_element(l->values.begin(), l->values.end());
}

float error_max(const PaneOutput& out) {
  float max = 0.0f;
  for (float e : out.error) max = std::max(max, e);
  return max;
}

View make_view(const PaneOutput& out, const ViewRequest& request) {
  switch (request.mode) {
    case ViewMode::image:
      return {out.image, "the frame's image", 0, std::nullopt};
    case ViewMode::heat:
      return heat_view(out, request);
    case ViewMode::error:
      return error_view(out, request);
    case ViewMode::diff:
      return diff_view(out, request);
    case ViewMode::channels: {
      const auto choice =
          channel_choice_from_string(request.layer.empty() ? "hsv/H" : request.layer);
      if (!choice)
        return {out.image, "unknown channel '" + request.layer + "' (e.g. hsv/S)", 0, std::nullopt};
      return {channel_image(out.image, *choice),
              to_string(*choice) + ": the channel's range, black to white", 0, std::nullopt};
    }
  }
  return {out.image, "", 0, std::nullopt};
}

}  // namespace cgw::gui
