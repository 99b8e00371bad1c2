// YIQ, the NTSC broadcast model: Y the luminance (all a black-and-white set shows), I and Q two
// colour-difference signals sent in less bandwidth. The matrix is the one of Foley, van Dam,
// Feiner, Hughes, Computer Graphics: Principles and Practice (2nd ed., 1990) §13.3.3:
//   Y = 0.299 R + 0.587 G + 0.114 B
//   I = 0.596 R - 0.275 G - 0.321 B
//   Q = 0.212 R - 0.523 G + 0.311 B
// Rows I and Q sum to 0, so every grey has I = Q = 0. The inverse is that matrix's exact inverse
// (cofactors over the determinant, evaluated in double at compile time), not a table rounded to
// three decimals, so YIQ -> RGB undoes RGB -> YIQ to within rounding.
#pragma once

#include <array>
#include <glm/glm.hpp>

namespace cgw {

using Matrix3 = std::array<std::array<double, 3>, 3>;  // rows

inline constexpr Matrix3 kRgbToYiq = {{
    {0.299, 0.587, 0.114},
    {0.596, -0.275, -0.321},
    {0.212, -0.523, 0.311},
}};

// The inverse of m by its adjugate (m must be invertible).
constexpr Matrix3 inverse(const Matrix3& m) {
  auto cofactor = [&m](int r, int c) {
    const int r0 = (r + 1) % 3, r1 = (r + 2) % 3, c0 = (c + 1) % 3, c1 = (c + 2) % 3;
    return m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
  };
  const double det = m[0][0] * cofactor(0, 0) + m[0][1] * cofactor(0, 1) + m[0][2] * cofactor(0, 2);
  Matrix3 out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[c][r] = cofactor(r, c) / det;  // transposed: the adjugate
  }
  return out;
}

inline constexpr Matrix3 kYiqToRgb = inverse(kRgbToYiq);

glm::dvec3 rgb_to_yiq(const glm::dvec3& rgb);
glm::dvec3 yiq_to_rgb(const glm::dvec3& yiq);

}  // namespace cgw
