// An ImGui context for one window or one headless run, with the workbench's settings: no
// imgui.ini (screenshots must not depend on a previous session), dark style, ImGui's font at
// one, two and three times its size.
#pragma once

struct ImGuiContext;

namespace cgw::gui {

inline constexpr float kClearColor[3] = {0.10f, 0.10f, 0.12f};

class ImGuiSession {
 public:
  ImGuiSession();
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;

 private:
  ImGuiContext* context_ = nullptr;
};

}  // namespace cgw::gui
