#include "gui/headless.h"

#include <GL/osmesa.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>

#include "color/channel_image.h"
#include "gl/osmesa_context.h"
#include "gui/imgui_session.h"
#include "gui/views.h"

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
  return draw([&app] { app.frame(); });
}

Image8 HeadlessCanvas::draw(const std::function<void()>& content) {
  parts_->context.make_current();
  ImGui_ImplOpenGL2_NewFrame();
  ImGui::NewFrame();
  content();
  ImGui::Render();
  begin_gl_frame(parts_->gl, width_, height_, kClearColor[0], kClearColor[1], kClearColor[2]);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  return read_back(parts_->gl, width_, height_);
}

namespace {
// --layer must name a layer some pane keeps (heat view) or a colour model's channel (channels
// view): an unknown name is a usage error listing the valid ones, not a silent fallback.
void check_layer(const WorkbenchApp& app, const GuiOptions& options) {
  if (options.layer.empty()) return;
  if (options.view == ViewMode::channels) {
    if (!channel_choice_from_string(options.layer)) {
      throw UsageError("--layer " + options.layer +
                       ": the channels view takes a colour model's channel: " +
                       join(all_channel_choices(), ", "));
    }
    return;
  }
  std::vector<std::string> known;
  for (int k = 0; k < app.pane_count(); ++k) {
    const auto& out = app.pane(k).output;
    if (!out) continue;
    if (find_layer(*out, options.layer)) return;
    for (const PixelLayer& l : out->layers) {
      if (std::find(known.begin(), known.end(), l.name) == known.end()) known.push_back(l.name);
    }
  }
  throw UsageError("--layer " + options.layer +
                   ": no pane keeps it; the panes keep: " + join(known, ", "));
}
}  // namespace

HeadlessFrame render_headless(const GuiOptions& options, int width, int height, int frames) {
  HeadlessCanvas canvas(width, height);
  HeadlessFrame result;
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  check_layer(app, options);
  const auto start = std::chrono::steady_clock::now();
  const int count = std::max(frames, 1);
  for (int k = 0; k < count; ++k) result.image = canvas.draw(app);
  const auto stop = std::chrono::steady_clock::now();
  result.ms_per_frame = std::chrono::duration<double, std::milli>(stop - start).count() / count;
  result.scene_error = app.scene_error();
  return result;
}

}  // namespace cgw::gui
