// Draws text into an Image8 on the CPU, with Dear ImGui's built-in font (ProggyClean, 13 px)
// rasterised by ImGui's own font atlas: labels on contact sheets need no GL and no font file.
#pragma once

#include <memory>
#include <string>

#include "io/image.h"

struct ImFontAtlas;
struct ImFont;

namespace cgw {

class TextRenderer {
 public:
  TextRenderer();
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  int line_height() const;
  int text_width(const std::string& text) const;
  // (x, y) is the top-left corner of the line. Pixels outside the image are skipped.
  void draw(Image8& image, int x, int y, const std::string& text, Rgb8 color) const;

 private:
  std::unique_ptr<ImFontAtlas> atlas_;
  ImFont* font_ = nullptr;
  const unsigned char* alpha_ = nullptr;
  int atlas_width_ = 0;
  int atlas_height_ = 0;
};

}  // namespace cgw
