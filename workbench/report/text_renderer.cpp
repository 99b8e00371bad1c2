#include "report/text_renderer.h"

#include <imgui.h>

#include <cmath>

namespace cgw {

TextRenderer::TextRenderer() : atlas_(std::make_unique<ImFontAtlas>()) {
  font_ = atlas_->AddFontDefault();
  unsigned char* pixels = nullptr;
  atlas_->GetTexDataAsAlpha8(&pixels, &atlas_width_, &atlas_height_);
  alpha_ = pixels;
}

TextRenderer::~TextRenderer() = default;

int TextRenderer::line_height() const { return static_cast<int>(std::ceil(font_->FontSize)) + 2; }

int TextRenderer::text_width(const std::string& text) const {
  float w = 0.0f;
  for (unsigned char c : text) w += font_->FindGlyph(static_cast<ImWchar>(c))->AdvanceX;
  return static_cast<int>(std::ceil(w));
}

void TextRenderer::draw(Image8& image, int x, int y, const std::string& text, Rgb8 color) const {
  float pen = static_cast<float>(x);
  for (unsigned char c : text) {
    const ImFontGlyph* g = font_->FindGlyph(static_cast<ImWchar>(c));
    const int gx0 = static_cast<int>(std::lround(g->U0 * static_cast<float>(atlas_width_)));
    const int gy0 = static_cast<int>(std::lround(g->V0 * static_cast<float>(atlas_height_)));
    const int gw =
        static_cast<int>(std::lround((g->U1 - g->U0) * static_cast<float>(atlas_width_)));
    const int gh =
        static_cast<int>(std::lround((g->V1 - g->V0) * static_cast<float>(atlas_height_)));
    const int ox = static_cast<int>(std::lround(pen + g->X0));
    const int oy = y + static_cast<int>(std::lround(g->Y0));
    for (int v = 0; v < gh; ++v) {
      for (int u = 0; u < gw; ++u) {
        const int px = ox + u, py = oy + v;
        if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
        const float a = alpha_[(gy0 + v) * atlas_width_ + gx0 + u] / 255.0f;
        if (a <= 0.0f) continue;
        Rgb8& d = image.at(px, py);
        auto blend = [a](std::uint8_t dst, std::uint8_t src) {
          return static_cast<std::uint8_t>(std::lround(dst + a * (src - dst)));
        };
        d = {blend(d.r, color.r), blend(d.g, color.g), blend(d.b, color.b)};
      }
    }
    pen += g->AdvanceX;
  }
}

}  // namespace cgw
