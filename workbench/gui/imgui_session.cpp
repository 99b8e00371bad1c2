#include "gui/imgui_session.h"

#include <imgui.h>

namespace cgw::gui {

ImGuiSession::ImGuiSession() {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
}

ImGuiSession::~ImGuiSession() { ImGui::DestroyContext(context_); }

}  // namespace cgw::gui
