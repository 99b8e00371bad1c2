// Pictures of measurements: per-pixel counters as heat maps, signed errors on a diverging map,
// where two results differ, and the colour bar that says what each colour of a map means (its
// scale and unit), drawn by the window (ImGui) and the CLI's PNGs (report/color_bar_image.h) from
// the same description.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/image.h"

namespace cgw {

// Colour for t in [0,1] on a perceptually ordered ramp (black, blue, cyan, green, yellow, red,
// white), so more work is brighter.
Rgb8 heat_color(double t);

// Where a count lies on the ramp: 0 is black (t = 0), 1..max_value run from the first blue
// (t = 1/6) to white (t = 1), in proportion to the value or, with `log`, to its logarithm (for
// counts that span decades, such as texel fetches: 1 fetch for nearest, hundreds for EWA).
double heat_position(std::uint32_t value, std::uint32_t max_value, bool log = false);

// values == 0 maps to black; 1..max_value along the ramp. max_value 0 means "the largest value".
Image8 heat_map(const std::vector<std::uint32_t>& values, int width, int height,
                std::uint32_t max_value = 0, bool log = false);

// What a heat map's counts are, for its colour bar.
struct HeatAxis {
  std::string unit;  // "polygons per pixel", "texels per pixel"
  bool log = false;  // heat_map's log scale
  // Count v stands for (v - offset) * step in the unit (level-of-detail codes: offset 1, step 0.1,
  // so code 1 is level 0); a count of 0 is "none" when offset > 0.
  double offset = 0.0, step = 1.0;
};

// A colour bar: the map's colours from its low end to its high end, and labelled values on it.
struct ColorBar {
  struct Tick {
    double position = 0.0;  // along the bar, 0 (left) to 1 (right)
    std::string label;
  };
  std::string title;         // what the values are: name, unit, scale
  std::vector<Rgb8> colors;  // evenly spaced samples, left to right
  std::vector<Tick> ticks;
};

// The bar of heat_map(values, w, h, max_value, axis.log): black for 0, then the ramp, ticks at
// round values of the axis's unit and at the top of the scale.
ColorBar heat_color_bar(const std::string& name, std::uint32_t max_value, const HeatAxis& axis);
// A value in [0, full_scale] at heat_color(ramp_start + (1 - ramp_start) * value / full_scale)
// (error heat maps: ramp_start 0 for the CLI's, above black where the window draws them over a
// dimmed image).
ColorBar ramp_color_bar(const std::string& title, double full_scale, double ramp_start = 0.0);

// Diverging colour for t in [-1, 1]: blue for negative, a light grey for 0, red for positive
// (Moreland's "cool to warm" map, K. Moreland, "Diverging Color Maps for Scientific
// Visualization", ISVC 2009, through five of its tabulated points), so the sign of an error reads
// at a glance and equal magnitudes are equally strong on both sides.
Rgb8 diverging_color(double t);
// Its bar: -full_scale to +full_scale.
ColorBar diverging_color_bar(const std::string& title, double full_scale);
// |error| beyond `threshold`: by more than the float rounding of an error that lies on it (an
// error of exactly one 8-bit step is within a one-step threshold).
bool beyond_threshold(float error, double threshold);
// Signed per-pixel errors on the diverging map, full scale at +-full_scale. Pixels where `mask`
// is 0 (not measured) or not beyond_threshold() (too small to count) show `under` dimmed, so the
// map marks only the errors that matter and one still sees where they are.
Image8 signed_error_map(const std::vector<float>& errors, double full_scale, double threshold,
                        const Image8& under, const std::vector<std::uint8_t>& mask);
// Signed error maps of texture filters against their truth: full scale at most a quarter of the
// range (larger errors saturate), so that the moderate errors of good filters still show.
inline constexpr double kSignedErrorFullScale = 0.25;
// A round full scale at or above `largest` (1, 2 or 5 times a power of ten), at least `floor`.
double round_full_scale(double largest, double floor);

// The reference image greyed and darkened, with the pixels where mask != 0 in bright magenta.
Image8 difference_image(const Image8& reference, const std::vector<std::uint8_t>& mask);

}  // namespace cgw
