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

struct OpenGl2Backend {
  OpenGl2Backend() { ImGui_ImplOpenGL2_Init(); }
  ~OpenGl2Backend() { ImGui_ImplOpenGL2_Shutdown(); }
  OpenGl2Backend(const OpenGl2Backend&) = delete;
  OpenGl2Backend& operator=(const OpenGl2Backend&) = delete;
};

}  // namespace

// In construction order; destroyed in reverse, the context last.
struct HeadlessCanvas::Parts {
  Parts(int width, int height) : context(width, height), gl(GlFunctions::load(osmesa_proc)) {}
  gl::OsMesaContext context;
  GlFunctions gl;
  ImGuiSession session;
  OpenGl2Backend backend;
};

HeadlessCanvas::HeadlessCanvas(int width, int height)
    : parts_(std::make_unique<Parts>(width, height)), width_(width), height_(height) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = {static_cast<float>(width), static_cast<float>(height)};
  io.DeltaTime = kFrameSeconds;
}

HeadlessCanvas::~HeadlessCanvas() = default;

const GlFunctions& HeadlessCanvas::gl() const { return parts_->gl; }

Image8 HeadlessCanvas::draw(WorkbenchApp& app) {
  parts_->context.make_current();
  ImGui_ImplOpenGL2_NewFrame();
  ImGui::NewFrame();
  app.frame();
  ImGui::Render();
  begin_gl_frame(parts_->gl, width_, height_, kClearColor[0], kClearColor[1], kClearColor[2]);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  return read_back(parts_->gl, width_, height_);
}

HeadlessFrame render_headless(const GuiOptions& options, int width, int height, int frames) {
  HeadlessCanvas canvas(width, height);
  HeadlessFrame result;
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  const auto start = std::chrono::steady_clock::now();
  const int count = std::max(frames, 1);
  for (int k = 0; k < count; ++k) result.image = canvas.draw(app);
  const auto stop = std::chrono::steady_clock::now();
  result.ms_per_frame = std::chrono::duration<double, std::milli>(stop - start).count() / count;
  result.scene_error = app.scene_error();
  return result;
}

}  // namespace cgw::gui
