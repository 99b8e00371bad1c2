#include "gl/gl_texture_timing.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

#include "color/srgb.h"
#include "gl/gl_texture_setup.h"
#include "gl/osmesa_context.h"

namespace cgw::gl {
namespace {

// Framebuffer objects are GL 3.0: reached through OSMesa's GetProcAddress like glClipControl.
struct FboFunctions {
  PFNGLGENFRAMEBUFFERSPROC gen_framebuffers;
  PFNGLBINDFRAMEBUFFERPROC bind_framebuffer;
  PFNGLDELETEFRAMEBUFFERSPROC delete_framebuffers;
  PFNGLGENRENDERBUFFERSPROC gen_renderbuffers;
  PFNGLBINDRENDERBUFFERPROC bind_renderbuffer;
  PFNGLDELETERENDERBUFFERSPROC delete_renderbuffers;
  PFNGLRENDERBUFFERSTORAGEPROC renderbuffer_storage;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC framebuffer_renderbuffer;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC check_framebuffer_status;
};

template <typename Fn>
Fn load(const char* name) {
  const auto fn = reinterpret_cast<Fn>(OSMesaGetProcAddress(name));
  if (fn == nullptr) throw std::runtime_error(std::string("gl: this OpenGL lacks ") + name);
  return fn;
}

FboFunctions load_fbo_functions() {
  return {load<PFNGLGENFRAMEBUFFERSPROC>("glGenFramebuffers"),
          load<PFNGLBINDFRAMEBUFFERPROC>("glBindFramebuffer"),
          load<PFNGLDELETEFRAMEBUFFERSPROC>("glDeleteFramebuffers"),
          load<PFNGLGENRENDERBUFFERSPROC>("glGenRenderbuffers"),
          load<PFNGLBINDRENDERBUFFERPROC>("glBindRenderbuffer"),
          load<PFNGLDELETERENDERBUFFERSPROC>("glDeleteRenderbuffers"),
          load<PFNGLRENDERBUFFERSTORAGEPROC>("glRenderbufferStorage"),
          load<PFNGLFRAMEBUFFERRENDERBUFFERPROC>("glFramebufferRenderbuffer"),
          load<PFNGLCHECKFRAMEBUFFERSTATUSPROC>("glCheckFramebufferStatus")};
}

// An sRGB8 colour buffer and a 24-bit depth buffer, bound for drawing while it lives.
class SrgbFramebuffer {
 public:
  SrgbFramebuffer(int w, int h) : gl_(load_fbo_functions()) {
    gl_.gen_framebuffers(1, &fbo_);
    gl_.bind_framebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.gen_renderbuffers(2, buffers_);
    gl_.bind_renderbuffer(GL_RENDERBUFFER, buffers_[0]);
    gl_.renderbuffer_storage(GL_RENDERBUFFER, GL_SRGB8_ALPHA8, w, h);
    gl_.framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                 buffers_[0]);
    gl_.bind_renderbuffer(GL_RENDERBUFFER, buffers_[1]);
    gl_.renderbuffer_storage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    gl_.framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers_[1]);
    if (gl_.check_framebuffer_status(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      release();
      throw std::runtime_error("gl: an sRGB8 framebuffer object is not supported here");
    }
  }
  ~SrgbFramebuffer() { release(); }
  SrgbFramebuffer(const SrgbFramebuffer&) = delete;
  SrgbFramebuffer& operator=(const SrgbFramebuffer&) = delete;

 private:
  void release() {
    gl_.bind_framebuffer(GL_FRAMEBUFFER, 0);
    gl_.delete_renderbuffers(2, buffers_);
    gl_.delete_framebuffers(1, &fbo_);
  }
  FboFunctions gl_;
  GLuint fbo_ = 0;
  GLuint buffers_[2] = {0, 0};
};

std::vector<int> rows_to_draw(int height, int stride) {
  std::vector<int> rows;
  for (int j = stride / 2; j < height; j += stride) rows.push_back(j);
  return rows;
}

}  // namespace

GlTexturedTiming time_textured_gl(const Scene& scene, const ScreenScene& screen,
                                  const std::vector<Texture>& textures, const std::string& filter,
                                  const OptionValues& options, const GlTimingOptions& timing,
                                  const std::function<void()>& between_frames) {
  const GlFilterSetup* setup = find_gl_filter(filter);
  if (setup == nullptr)
    throw std::runtime_error("gl: no GL counterpart for texture filter " + filter);
  if (timing.repeat < 1 || timing.row_stride < 1 || timing.warm_frames < 0) {
    throw std::invalid_argument("gl timing: repeat and stride >= 1, warm frames >= 0");
  }
  setenv("GALLIVM_PERF", "no_filter_hacks", /*overwrite=*/1);
  const int w = screen.width(), h = screen.height();
  OsMesaContext context(w, h);
  SrgbFramebuffer framebuffer(w, h);
  set_up_textured_state(screen);
  glEnable(GL_FRAMEBUFFER_SRGB);
  const std::map<int, unsigned> names =
      upload_scene_textures(scene, screen, textures, *setup, filter, options);

  const std::vector<int> rows =
      timing.row_stride == 1 ? std::vector<int>{} : rows_to_draw(h, timing.row_stride);
  const auto draw_frame = [&] {
    if (rows.empty()) {
      draw_textured_polygons(scene, screen, names);
      return;
    }
    glEnable(GL_SCISSOR_TEST);
    for (int j : rows) {
      glScissor(0, j, w, 1);  // the upper-left origin makes window row j our row j
      draw_textured_polygons(scene, screen, names);
    }
    glDisable(GL_SCISSOR_TEST);
  };

  // The untimed first pass: one row, which makes llvmpipe compile what the frame needs.
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, h / 2, w, 1);
  draw_textured_polygons(scene, screen, names);
  glDisable(GL_SCISSOR_TEST);
  glFinish();

  GlTexturedTiming out;
  for (int r = 0; r < timing.repeat; ++r) {
    for (int k = 0; k < timing.warm_frames; ++k) {
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      draw_frame();
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    const auto t0 = std::chrono::steady_clock::now();
    draw_frame();
    glFinish();
    out.frame_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (between_frames) between_frames();
  }
  glDisable(GL_FRAMEBUFFER_SRGB);  // read the stored sRGB codes as they are
  std::vector<std::uint8_t> rgba(std::size_t(w) * std::size_t(h) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  delete_textures(names);

  out.width = w;
  out.height = h;
  out.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  out.linear.resize(std::size_t(w) * std::size_t(h));
  out.covered.resize(out.linear.size());
  out.row_drawn.assign(std::size_t(h), rows.empty() ? 1 : 0);
  for (int j : rows) out.row_drawn[std::size_t(j)] = 1;
  for (std::size_t k = 0; k < out.linear.size(); ++k) {
    for (int c = 0; c < 3; ++c)
      out.linear[k][c] = srgb_to_linear(static_cast<float>(rgba[4 * k + std::size_t(c)]) / 255.0f);
    out.covered[k] = rgba[4 * k + 3] != 0 ? 1 : 0;  // every texture here is opaque
    out.samples += out.covered[k];
  }
  return out;
}

}  // namespace cgw::gl
