#include "gui/window.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <string>

#include "gui/imgui_session.h"
#include "io/image_io.h"

namespace cgw::gui {
namespace {

constexpr double kIdleWaitSeconds = 1.0 / 30.0;  // redraws at least this often (progress, replay)
constexpr const char* kGlslVersion = "#version 130";
constexpr unsigned kBackBuffer = 0x0405;  // GL_BACK

std::string glfw_error;

void remember_glfw_error(int /*code*/, const char* message) { glfw_error = message; }

void* glfw_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

// glfwInit/glfwTerminate and the window, undone in reverse order whatever happens.
class GlfwWindow {
 public:
  GlfwWindow(int width, int height) {
    glfwSetErrorCallback(remember_glfw_error);
    if (glfwInit() == GLFW_FALSE) {
      throw std::runtime_error("cannot open a window (is DISPLAY set?): GLFW: " + glfw_error);
    }
    window_ = glfwCreateWindow(width, height, "CG Workbench", nullptr, nullptr);
    if (window_ == nullptr) {
      glfwTerminate();
      throw std::runtime_error("cannot create a window with OpenGL: GLFW: " + glfw_error);
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
  }
  ~GlfwWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;
  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

class Backends {
 public:
  explicit Backends(GLFWwindow* window) {
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    if (!ImGui_ImplOpenGL3_Init(kGlslVersion)) {
      ImGui_ImplGlfw_Shutdown();
      throw std::runtime_error("ImGui's OpenGL3 backend cannot start in this window");
    }
  }
  ~Backends() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
  }
  Backends(const Backends&) = delete;
  Backends& operator=(const Backends&) = delete;
};

void write_capture(const GlFunctions& gl, int width, int height,
                   const std::filesystem::path& path) {
  gl.ReadBuffer(kBackBuffer);
  write_png(path, read_back(gl, width, height));
}

}  // namespace

int run_window(const GuiOptions& options, const WindowOptions& window_options) {
  const GlfwWindow window(window_options.width, window_options.height);
  const GlFunctions gl = GlFunctions::load(glfw_proc);
  const ImGuiSession session;
  const Backends backends(window.get());
  WorkbenchApp app(options, gl);

  const auto start = std::chrono::steady_clock::now();
  auto first_with_results = start;
  int frames_with_results = 0;
  while (glfwWindowShouldClose(window.get()) == GLFW_FALSE) {
    if (window_options.frames > 0) {
      glfwPollEvents();  // scripted: as fast as it draws
    } else {
      glfwWaitEventsTimeout(kIdleWaitSeconds);
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    app.frame();
    ImGui::Render();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window.get(), &width, &height);
    begin_gl_frame(gl, width, height, kClearColor[0], kClearColor[1], kClearColor[2]);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (window_options.frames > 0) {
      if (app.results_ready() && frames_with_results++ == 0)
        first_with_results = std::chrono::steady_clock::now();
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const bool timed_out = waited > window_options.max_wait_seconds;
      if (frames_with_results >= window_options.frames || timed_out) {
        if (!window_options.capture.empty())
          write_capture(gl, width, height, window_options.capture);
        if (timed_out) {
          std::cerr << "error: the panes' results did not arrive within "
                    << window_options.max_wait_seconds << " s\n";
          return 1;
        }
        // From the first frame with results to the last: frames drawn, swaps included.
        const double ms = std::chrono::duration<double, std::milli>(
                              std::chrono::steady_clock::now() - first_with_results)
                              .count();
        std::cout << "drew " << frames_with_results << " frames with results at " << width << "x"
                  << height << ", " << ms / std::max(frames_with_results - 1, 1) << " ms per frame"
                  << (window_options.capture.empty() ? ""
                                                     : ", wrote " + window_options.capture.string())
                  << "\n";
        return 0;
      }
    }
    glfwSwapBuffers(window.get());
  }
  return 0;
}

}  // namespace cgw::gui
