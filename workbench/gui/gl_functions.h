// The GL functions the workbench window calls itself (texture upload, read-back), as ONE table of
// pointers. Why not call gl* directly: the workbench links libOSMesa, which exports every gl*
// symbol, so a direct call always lands in OSMesa, even while a GLFW window's context is current.
// The table is filled from glfwGetProcAddress for the window and from OSMesaGetProcAddress for
// headless frames, and the same code draws the pane images in both.
#pragma once

#include "io/image.h"

namespace cgw::gui {

struct GlFunctions {
  using ProcLoader = void* (*)(const char* name);

  void (*GenTextures)(int n, unsigned* textures) = nullptr;
  void (*DeleteTextures)(int n, const unsigned* textures) = nullptr;
  void (*BindTexture)(unsigned target, unsigned texture) = nullptr;
  void (*TexParameteri)(unsigned target, unsigned name, int value) = nullptr;
  void (*TexImage2D)(unsigned target, int level, int internal_format, int width, int height,
                     int border, unsigned format, unsigned type, const void* pixels) = nullptr;
  void (*PixelStorei)(unsigned name, int value) = nullptr;
  void (*ReadPixels)(int x, int y, int width, int height, unsigned format, unsigned type,
                     void* pixels) = nullptr;
  void (*ReadBuffer)(unsigned mode) = nullptr;
  void (*Viewport)(int x, int y, int width, int height) = nullptr;
  void (*ClearColor)(float r, float g, float b, float a) = nullptr;
  void (*Clear)(unsigned mask) = nullptr;
  void (*Finish)() = nullptr;

  // Throws std::runtime_error naming the first function the loader does not know.
  static GlFunctions load(ProcLoader loader);
};

// A texture for one image: created on first upload, resized as needed.
class GlTexture {
 public:
  explicit GlTexture(const GlFunctions& gl) : gl_(&gl) {}
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  // Sampled nearest, so magnified pixels stay square.
  void upload(const Image8& image);
  unsigned id() const { return id_; }

 private:
  const GlFunctions* gl_;
  unsigned id_ = 0;
};

// The current read framebuffer, row 0 at the top (GL's row 0 is the bottom).
Image8 read_back(const GlFunctions& gl, int width, int height);

// The back buffer is cleared and sized before ImGui draws into it.
void begin_gl_frame(const GlFunctions& gl, int width, int height, float r, float g, float b);

}  // namespace cgw::gui
