// How a z-buffer stores depth. Every format turns the exact window depth z_w in [0,1] (from the
// polygon's plane, in double) into a stored key where SMALLER IS NEARER, so one comparison
// (depth_wins) serves all of them; decode() gives back the window depth the key stands for.
//
//   float32   z_w rounded to the nearest float: steps of 2^-24 near z_w = 1, where perspective
//             puts almost everything.
//   fixed24   round(z_w * (2^24 - 1)) as an integer (OpenGL's conversion of depth to a
//             fixed-point buffer, GL 4.6 section 13.8.1): a uniform step of 1 / (2^24 - 1).
//   fixed16   the same with 16 bits: a step of 1 / 65535.
//   reversed  reversed-Z: 1 - z_w stored as a float, so that the far, crowded end of the range
//             sits near 0 where floats are densest; the float's relative precision then
//             roughly cancels the perspective compression.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

namespace cgw {

enum class DepthFormat { float32, fixed24, fixed16, reversed };

std::string_view to_string(DepthFormat format);
std::optional<DepthFormat> depth_format_from_string(std::string_view name);

struct Float32Depth {
  using Key = float;
  static Key encode(double z) { return static_cast<float>(z); }
  static float decode(Key k) { return k; }
};

template <int Bits>
struct FixedDepth {
  using Key = std::uint32_t;
  static constexpr double kMax = static_cast<double>((std::uint64_t{1} << Bits) - 1);
  static Key encode(double z) {
    const double clamped = z < 0.0 ? 0.0 : (z > 1.0 ? 1.0 : z);
    return static_cast<Key>(std::lround(clamped * kMax));
  }
  static float decode(Key k) { return static_cast<float>(static_cast<double>(k) / kMax); }
};

struct ReversedFloat32Depth {
  // Stored as -(1 - z_w) so that smaller is still nearer; negation is exact.
  using Key = float;
  static Key encode(double z) { return -static_cast<float>(1.0 - z); }
  static float decode(Key k) { return static_cast<float>(1.0 + static_cast<double>(k)); }
};

}  // namespace cgw
