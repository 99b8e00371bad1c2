// The procedural text page is readable text: the font covers every character it prints, its
// glyphs are distinct, and the page's first line starts with the word it should, dot for dot.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "texture/glyphs_5x7.h"
#include "texture/procedural.h"

namespace cgw {
namespace {

TEST(TextureProcedural, FontHasDistinctGlyphsForLettersDigitsAndPunctuation) {
  const std::string chars =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789.,:;-'()!?=/+";
  std::set<Glyph5x7> seen;
  for (char c : chars) {
    const Glyph5x7* g = glyph_5x7(c);
    ASSERT_NE(g, nullptr) << c;
    for (std::uint8_t row : *g) EXPECT_LT(row, 32) << c;  // five dots a row
    EXPECT_TRUE(seen.insert(*g).second) << c << " looks like another glyph";
  }
  EXPECT_EQ(glyph_5x7('\x7f'), nullptr);
  EXPECT_EQ(glyph_5x7(static_cast<char>(0xE4)), nullptr);  // beyond ASCII: no glyph, no crash
  EXPECT_FALSE(glyph_dot(*glyph_5x7('A'), 7, 0));          // outside the cell
}

TEST(TextureProcedural, TextPageLinesStartWithTheWordsInTheFont) {
  // One texel per dot: a line is 7 + 3 dots high, a glyph 5 + 1 wide; 4 lines of 20 columns.
  TextureDesc d;
  d.procedural = ProceduralKind::text;
  d.width = 120, d.height = 40, d.cells = 4;
  d.color_a = glm::vec3(1.0f), d.color_b = glm::vec3(0.0f);
  const TextureLevel page = procedural_levels(d).front();
  const auto ink = [&](int i, int j) { return page.at(i, j).r > 0.5f; };
  const std::string first = "Texture mapping";  // the first words, 15 of the line's 20 columns
  for (std::size_t k = 0; k < first.size(); ++k) {
    const Glyph5x7& g = *glyph_5x7(first[k]);
    for (int row = 0; row < 10; ++row) {
      for (int col = 0; col < 6; ++col) {
        ASSERT_EQ(ink(int(k) * 6 + col, row), glyph_dot(g, row, col))
            << first[k] << " row " << row << " col " << col;
      }
    }
  }
  // Line 2 goes on with the next word, "gives": word wrap, not a cut through it.
  const Glyph5x7& g = *glyph_5x7('g');
  for (int row = 0; row < 7; ++row) {
    for (int col = 0; col < 5; ++col) EXPECT_EQ(ink(col, 10 + row), glyph_dot(g, row, col));
  }
}

}  // namespace
}  // namespace cgw
