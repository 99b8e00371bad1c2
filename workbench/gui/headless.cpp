#include "gui/headless.h"

#include <chrono>

#include <GL/osmesa.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include "gl/osmesa_context.h"
#include "gui/imgui_session.h"

namespace cgw::gui {
namespace {

constexpr float kFrameSeconds = 1.0f / 60.0f;

void* osmesa_proc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

}  // namespace

HeadlessFrame render_headless(const GuiOptions& options, int width, int height, int frames) {
  gl::OsMesaContext context(width, height);
  const GlFunctions gl = GlFunctions::load(osmesa_proc);
  const ImGuiSession session;
  ImGui_ImplOpenGL2_Init();
  struct Backend {
    ~Backend() { ImGui_ImplOpenGL2_Shutdown(); }
  } backend;
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = {static_cast<float>(width), static_cast<float>(height)};
  io.DeltaTime = kFrameSeconds;

  HeadlessFrame result;
  WorkbenchApp app(options, gl);
  app.wait_for_results();
  const auto start = std::chrono::steady_clock::now();
  const int count = std::max(frames, 1);
  std::vector<std::uint8_t> rgb;
  for (int k = 0; k < count; ++k) {
    context.make_current();
    ImGui_ImplOpenGL2_NewFrame();
    ImGui::NewFrame();
    app.frame();
    ImGui::Render();
    begin_gl_frame(gl, width, height, kClearColor[0], kClearColor[1], kClearColor[2]);
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    rgb = read_back_rgb(gl, width, height);
  }
  const auto stop = std::chrono::steady_clock::now();
  result.ms_per_frame = std::chrono::duration<double, std::milli>(stop - start).count() / count;
  result.image = Image8(width, height);
  for (std::size_t k = 0; k < result.image.pixels.size(); ++k) {
    result.image.pixels[k] = {rgb[3 * k], rgb[3 * k + 1], rgb[3 * k + 2]};
  }
  result.scene_error = app.scene_error();
  return result;
}

}  // namespace cgw::gui
