// sat: the footprint's axis-aligned bounding rectangle, averaged exactly from a summed-area
// table (summed_area_table.h), on the base level:
//   1. centre (u w, v h); half-extents from the derivatives: (|du/dx| + |du/dy|) w / 2, likewise
//      for v; both at most half a texel is magnification: bilinear instead; otherwise at least
//      half a texel, at most kMaxPeriods texture sizes,
//   2. corners rounded to whole texels (a rectangle of at least one texel),
//   3. repeat: the table is extended periodically, so a rectangle may cross the edge any number
//      of times; clamp_to_border: the part outside weighs the border colour; clamp_to_edge and
//      mirrored_repeat: the rectangle is clamped to the texture (an approximation),
//   4. average = four-corner sum / area.
// A rotated footprint's bounding box is larger than the footprint: sat blurs at 45 degrees.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "texture/registry.h"
#include "texture/summed_area_table.h"

namespace cgw {
namespace {

constexpr int kChannels = 4;
constexpr double kMaxPeriods = 32.0;              // keeps periodic sums inside 64-bit range
constexpr double kMagnificationHalfExtent = 0.5;  // texels

std::int64_t floor_div(std::int64_t a, std::int64_t n) {
  const std::int64_t q = a / n;
  return (a % n != 0 && (a < 0) != (n < 0)) ? q - 1 : q;
}

template <typename Sum>
class Sat final : public TextureFilter {
  // Integer tables sum in signed 64 bits (periodic sums subtract); float tables stay float,
  // so the float32 variant shows float32's own rounding.
  using Acc = std::conditional_t<std::is_integral_v<Sum>, std::int64_t, float>;

 public:
  explicit Sat(const Texture& t) : texture_(t), table_(make_table(t.base())) {}

  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    ++c.probes;
    const int w = table_.width(), h = table_.height();
    // The centre kept within 2^30 texels, NaN at the limit, as texel_detail::clamp_to_int keeps
    // texel indices: beyond it the corners below would overflow their 64-bit sums.
    const auto in_range = [](double t) {
      constexpr double kLimit = 1073741824.0;
      return !(t < kLimit) ? kLimit : (t < -kLimit ? -kLimit : t);
    };
    const double cx = in_range(f.uv.x * w), cy = in_range(f.uv.y * h);
    const double raw_hx = (std::abs(f.duv_dx.x) + std::abs(f.duv_dy.x)) * w / 2;
    const double raw_hy = (std::abs(f.duv_dx.y) + std::abs(f.duv_dy.y)) * h / 2;
    // Magnification (the rectangle within one texel both ways): the bilinear magnification
    // filter, as OpenGL pairs every minification filter with one.
    if (raw_hx <= kMagnificationHalfExtent && raw_hy <= kMagnificationHalfExtent) {
      return sample_bilinear(texture_.base(), texture_.sampling, f.uv, c.fetches);
    }
    // At least half a texel, at most kMaxPeriods sizes; a NaN extent is taken as the most.
    const auto extent = [](double raw, double most) {
      return !(raw <= most) ? most : std::max(raw, 0.5);
    };
    const double hx = extent(raw_hx, kMaxPeriods * w), hy = extent(raw_hy, kMaxPeriods * h);
    auto x0 = static_cast<std::int64_t>(std::lround(cx - hx)),
         x1 = static_cast<std::int64_t>(std::lround(cx + hx));
    auto y0 = static_cast<std::int64_t>(std::lround(cy - hy)),
         y1 = static_cast<std::int64_t>(std::lround(cy + hy));
    if (x1 <= x0) x1 = x0 + 1;
    if (y1 <= y0) y1 = y0 + 1;
    const TextureSampling& s = texture_.sampling;
    const double area = static_cast<double>((x1 - x0) * (y1 - y0));
    const bool periodic = s.wrap_s == WrapMode::repeat && s.wrap_t == WrapMode::repeat;
    if (!periodic) {
      const auto cx0 = std::clamp<std::int64_t>(x0, 0, w), cx1 = std::clamp<std::int64_t>(x1, 0, w);
      const auto cy0 = std::clamp<std::int64_t>(y0, 0, h), cy1 = std::clamp<std::int64_t>(y1, 0, h);
      const bool border =
          s.wrap_s == WrapMode::clamp_to_border || s.wrap_t == WrapMode::clamp_to_border;
      if (border) {
        const double inside = static_cast<double>((cx1 - cx0) * (cy1 - cy0));
        glm::vec4 sum = inside > 0 ? box_sum(cx0, cy0, cx1, cy1, c) : glm::vec4(0.0f);
        return (sum + static_cast<float>(area - inside) * s.border) / static_cast<float>(area);
      }
      // Clamped to the texture, keeping at least the edge texel.
      x0 = std::min<std::int64_t>(cx0, w - 1), x1 = std::max(cx1, x0 + 1);
      y0 = std::min<std::int64_t>(cy0, h - 1), y1 = std::max(cy1, y0 + 1);
      return box_sum(x0, y0, x1, y1, c) / static_cast<float>((x1 - x0) * (y1 - y0));
    }
    // Repeat: the same rectangle whole periods over sums the same texels; moved to start in the
    // first period, the periodic sums stay small wherever the footprint lies (far out, qx qy of
    // extended() would overflow 64 bits).
    const std::int64_t shift_x = floor_div(x0, w) * w, shift_y = floor_div(y0, h) * h;
    return box_sum(x0 - shift_x, y0 - shift_y, x1 - shift_x, y1 - shift_y, c) /
           static_cast<float>(area);
  }

  std::size_t memory_bytes() const override { return table_.bytes() + texture_.base().bytes(); }

 private:
  static SummedAreaTable<Sum> make_table(const TextureLevel& base) {
    return SummedAreaTable<Sum>(base.width, base.height, kChannels, [&](int i, int j, int ch) {
      const double v = std::clamp(static_cast<double>(base.at(i, j)[ch]), 0.0, kSatMaxValue);
      if constexpr (std::is_integral_v<Sum>) {
        return static_cast<Sum>(std::llround(v * kSatFixedOne));
      } else {
        return static_cast<Sum>(v);
      }
    });
  }

  // The periodic extension of S: with X = qx w + rx (0 <= rx < w), likewise Y,
  //   S_ext(X, Y) = qx qy S(w, h) + qx S(w, ry) + qy S(rx, h) + S(rx, ry).
  Acc extended(std::int64_t X, std::int64_t Y, int ch, SampleCounters& c) const {
    const int w = table_.width(), h = table_.height();
    const std::int64_t qx = floor_div(X, w), qy = floor_div(Y, h);
    const int rx = static_cast<int>(X - qx * w), ry = static_cast<int>(Y - qy * h);
    if (qx == 0 && qy == 0) return static_cast<Acc>(table_.at(rx, ry, ch));
    c.fetches.texels += ch == 0 ? 3 : 0;  // three more table entries than a plain corner
    return static_cast<Acc>(qx * qy) * static_cast<Acc>(table_.at(w, h, ch)) +
           static_cast<Acc>(qx) * static_cast<Acc>(table_.at(w, ry, ch)) +
           static_cast<Acc>(qy) * static_cast<Acc>(table_.at(rx, h, ch)) +
           static_cast<Acc>(table_.at(rx, ry, ch));
  }

  glm::vec4 box_sum(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1,
                    SampleCounters& c) const {
    c.fetches.texels += 4;  // four corners, all channels of each
    glm::vec4 out;
    for (int ch = 0; ch < kChannels; ++ch) {
      const Acc sum = extended(x1, y1, ch, c) - extended(x0, y1, ch, c) - extended(x1, y0, ch, c) +
                      extended(x0, y0, ch, c);
      out[ch] = static_cast<float>(std::is_integral_v<Sum> ? static_cast<double>(sum) / kSatFixedOne
                                                           : static_cast<double>(sum));
    }
    return out;
  }

  const Texture& texture_;
  SummedAreaTable<Sum> table_;
};

}  // namespace

TextureFilterInfo sat_info() {
  return {
      .name = "sat",
      .summary = "summed-area table: the footprint's bounding rectangle averaged from four reads",
      .options = {{"precision",
                   "exact: 64-bit integer sums of 16-bit fixed-point texels; float32: float sums "
                   "(loses low bits on large textures, for comparison)",
                   "exact",
                   {"exact", "float32"}}},
      .create = [](const OptionValues& v, const Texture& t) -> std::unique_ptr<TextureFilter> {
        if (v.at("precision") == "float32") return std::make_unique<Sat<float>>(t);
        return std::make_unique<Sat<std::uint64_t>>(t);
      }};
}

}  // namespace cgw
