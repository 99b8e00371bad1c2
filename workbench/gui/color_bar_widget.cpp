#include "gui/color_bar_widget.h"

#include <imgui.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace cgw::gui {
namespace {

constexpr float kStripHeight = 10.0f;
constexpr float kTickLength = 3.0f;
constexpr float kLabelGap = 6.0f;
constexpr ImU32 kTickColor = IM_COL32(230, 230, 235, 255);
constexpr ImU32 kFrameColor = IM_COL32(110, 110, 118, 255);

}  // namespace

float color_bar_height() {
  return ImGui::GetTextLineHeightWithSpacing() + kStripHeight + kTickLength +
         ImGui::GetTextLineHeight() + ImGui::GetStyle().ItemSpacing.y;
}

void color_bar_widget(const ColorBar& bar, float width) {
  ImGui::TextUnformatted(bar.title.c_str());
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float line = ImGui::GetTextLineHeight();
  ImGui::Dummy({width, kStripHeight + kTickLength + line});
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const std::size_t n = bar.colors.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Rgb8 c = bar.colors[k];
    const float x0 = p0.x + width * float(k) / float(n),
                x1 = p0.x + width * float(k + 1) / float(n);
    draw->AddRectFilled({x0, p0.y}, {x1 + 0.5f, p0.y + kStripHeight}, IM_COL32(c.r, c.g, c.b, 255));
  }
  draw->AddRect({p0.x - 1.0f, p0.y - 1.0f}, {p0.x + width + 1.0f, p0.y + kStripHeight + 1.0f},
                kFrameColor);
  // The ends first: a label in between that would overlap one already drawn is left out.
  std::vector<const ColorBar::Tick*> order;
  for (const ColorBar::Tick& t : bar.ticks) order.push_back(&t);
  if (order.size() > 2) std::swap(order[1], order.back());
  std::vector<std::pair<float, float>> drawn;
  const float tick_top = p0.y + kStripHeight + 1.0f;
  for (const ColorBar::Tick* t : order) {
    const float at = p0.x + static_cast<float>(t->position) * width;
    draw->AddLine({at, tick_top}, {at, tick_top + kTickLength}, kTickColor);
    const float w = ImGui::CalcTextSize(t->label.c_str()).x;
    const float left = std::clamp(at - w / 2.0f, p0.x, std::max(p0.x, p0.x + width - w));
    const bool overlaps = std::any_of(drawn.begin(), drawn.end(), [&](const auto& d) {
      return left < d.second + kLabelGap && d.first < left + w + kLabelGap;
    });
    if (overlaps) continue;
    draw->AddText({left, tick_top + kTickLength}, kTickColor, t->label.c_str());
    drawn.push_back({left, left + w});
  }
}

}  // namespace cgw::gui
