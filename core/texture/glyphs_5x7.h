// A 5 x 7 dot-matrix font for the procedural text page (procedural.h): upper and lower case
// letters, digits, and the punctuation the page uses. Core has no font library, and a
// teaching texture needs readable words: thin strokes, serif-less edges at every angle.
#pragma once

#include <array>
#include <cstdint>

namespace cgw {

inline constexpr int kGlyphColumns = 5, kGlyphRows = 7;
using Glyph5x7 =
    std::array<std::uint8_t, kGlyphRows>;  // a row's dots in its low 5 bits, left first

// The glyph of c, or nullptr for a character the font does not have.
const Glyph5x7* glyph_5x7(char c);
// Whether dot (row, column) is ink; false outside the 5 x 7 cell.
bool glyph_dot(const Glyph5x7& g, int row, int column);

}  // namespace cgw
