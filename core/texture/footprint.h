// What a filter is told about one pixel: the texture coordinate at its centre and the screen
// derivatives of (u, v), all in normalised texture space (1 = one texture width / height).
// The level of detail follows OpenGL 4.6 section 8.14.1 (equations 8.4-8.8):
//   rho = max( |d(u w, v h)/dx|, |d(u w, v h)/dy| )      (lengths in base-level texels)
//   lambda = clamp(log2(rho) + bias, min_lod, max_lod)
// and level selection section 8.14.3: nearest mip  d = 0 if lambda <= 1/2, else ceil(lambda + 1/2)
// - 1; linear mip  d1 = floor(lambda), d2 = d1 + 1, blend by frac(lambda); both clamped to the last
// level.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <span>
#include <vector>

#include "texture/lod_log2.h"

namespace cgw {

struct Footprint {
  glm::dvec2 uv{0.0};
  glm::dvec2 duv_dx{0.0};  // (du/dx, dv/dx)
  glm::dvec2 duv_dy{0.0};
};

// A run of neighbouring pixels' footprints field by field (structure of arrays), so that four
// neighbours' u, say, are one vector load and their row's mapping writes them as one store.
// A view into a FootprintBuffer.
struct FootprintRun {
  const double* u = nullptr;
  const double* v = nullptr;
  const double* du_dx = nullptr;
  const double* dv_dx = nullptr;
  const double* du_dy = nullptr;
  const double* dv_dy = nullptr;
  std::size_t count = 0;
  std::size_t size() const { return count; }
  Footprint operator[](std::size_t k) const {
    return {{u[k], v[k]}, {du_dx[k], dv_dx[k]}, {du_dy[k], dv_dy[k]}};
  }
};

// Room for runs of up to `capacity` footprints.
class FootprintBuffer {
 public:
  struct Fields {
    double *u, *v, *du_dx, *dv_dx, *du_dy, *dv_dy;
  };
  explicit FootprintBuffer(std::size_t capacity) : capacity_(capacity), data_(6 * capacity) {}
  explicit FootprintBuffer(std::span<const Footprint> footprints)
      : FootprintBuffer(footprints.size()) {
    for (std::size_t k = 0; k < footprints.size(); ++k) set(k, footprints[k]);
  }
  std::size_t capacity() const { return capacity_; }
  Fields fields() {
    double* d = data_.data();
    const std::size_t c = capacity_;
    return {d, d + c, d + 2 * c, d + 3 * c, d + 4 * c, d + 5 * c};
  }
  void set(std::size_t k, const Footprint& f) {
    const Fields to = fields();
    to.u[k] = f.uv.x, to.v[k] = f.uv.y, to.du_dx[k] = f.duv_dx.x, to.dv_dx[k] = f.duv_dx.y;
    to.du_dy[k] = f.duv_dy.x, to.dv_dy[k] = f.duv_dy.y;
  }
  // The first n.
  FootprintRun run(std::size_t n) const {
    const double* d = data_.data();
    const std::size_t c = capacity_;
    return {d, d + c, d + 2 * c, d + 3 * c, d + 4 * c, d + 5 * c, std::min(n, c)};
  }

 private:
  std::size_t capacity_;
  std::vector<double> data_;  // u[capacity], v[capacity], du_dx[capacity], ...
};

// The two screen-axis vectors of the footprint, in texels of a width x height level.
struct TexelAxes {
  glm::dvec2 x{0.0};
  glm::dvec2 y{0.0};
};
inline TexelAxes texel_axes(const Footprint& f, int width, int height) {
  const glm::dvec2 scale(width, height);
  return {f.duv_dx * scale, f.duv_dy * scale};
}

struct LodOptions {
  double bias = 0.0;
  double min_lod = -1000.0;  // OpenGL's defaults
  double max_lod = 1000.0;
};

// log2(rho); -infinity for a zero footprint (magnification without limit).
// This and the level choices below are inline: every filter calls them once or more per sample.
// Taken as log2(rho^2) / 2: the same number without two square roots; log2 is lod_log2.h's,
// which the four-sample loops of the mip modes evaluate to the same bits.
inline double unclamped_lod(const Footprint& f, int width, int height) {
  const TexelAxes a = texel_axes(f, width, height);
  const double rho2 = std::max(glm::dot(a.x, a.x), glm::dot(a.y, a.y));
  return rho2 > 0.0 ? 0.5 * lod_log2(rho2) : -std::numeric_limits<double>::infinity();
}
// The approximation Mesa's llvmpipe makes (the spec allows approximating lambda):
// lambda = log2(rho^2) / 2 with log2(m 2^e) taken as e + (m - 1), m in [1, 2): piecewise linear,
// up to 0.043 below the exact value. Used to compare with that GL; never a default.
double piecewise_linear_lod(const Footprint& f, int width, int height);
// A footprint with no size (derivatives of inf - inf) has a NaN lambda: it is taken as the
// largest, so every level choice after this sees a number it can cast.
inline double clamp_lod(double lambda_base, const LodOptions& options) {
  const double lambda = lambda_base + options.bias;
  return lambda == lambda ? std::clamp(lambda, options.min_lod, options.max_lod) : options.max_lod;
}

struct LevelChoice {
  int level0 = 0;
  int level1 = 0;
  float weight1 = 0.0f;  // of level1; 0 for a nearest-mip choice
};
// `last_level` is the index of the smallest level (q in the spec).
inline LevelChoice nearest_level(double lambda, int last_level) {
  if (lambda <= 0.5) return {0, 0, 0.0f};
  const int d = static_cast<int>(std::ceil(lambda + 0.5)) - 1;
  const int level = std::min(d, last_level);
  return {level, level, 0.0f};
}
inline LevelChoice linear_levels(double lambda, int last_level) {
  if (lambda <= 0.0) return {0, 0, 0.0f};
  if (lambda >= last_level) return {last_level, last_level, 0.0f};
  const double floor_lambda = std::floor(lambda);  // (lambda - d1 without converting d1 back)
  const int d1 = static_cast<int>(floor_lambda);
  return {d1, d1 + 1, static_cast<float>(lambda - floor_lambda)};
}

}  // namespace cgw
