#include "gui/imgui_session.h"

#include <imgui.h>

namespace cgw::gui {
namespace {

constexpr int kFontSizes = 3;
constexpr float kBaseFontPixels = 13.0f;

}  // namespace

ImGuiSession::ImGuiSession() {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  ImGui::StyleColorsDark();
  // ImGui's own font (ProggyClean, drawn on a 13-pixel grid) at whole multiples of its size, so
  // that a larger text size for a projector stays sharp (WorkbenchApp picks the nearest).
  for (int k = 1; k <= kFontSizes; ++k) {
    ImFontConfig config;
    config.SizePixels = kBaseFontPixels * static_cast<float>(k);
    io.Fonts->AddFontDefault(&config);
  }
}

ImGuiSession::~ImGuiSession() { ImGui::DestroyContext(context_); }

}  // namespace cgw::gui
