#include "gui/gl_functions.h"

#include <GL/gl.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace cgw::gui {
namespace {

template <typename Fn>
void load_one(GlFunctions::ProcLoader loader, const char* name, Fn& slot) {
  void* address = loader(name);
  if (address == nullptr) throw std::runtime_error(std::string("OpenGL: no function ") + name);
  slot = reinterpret_cast<Fn>(address);
}

}  // namespace

GlFunctions GlFunctions::load(ProcLoader loader) {
  GlFunctions gl;
  load_one(loader, "glGenTextures", gl.GenTextures);
  load_one(loader, "glDeleteTextures", gl.DeleteTextures);
  load_one(loader, "glBindTexture", gl.BindTexture);
  load_one(loader, "glTexParameteri", gl.TexParameteri);
  load_one(loader, "glTexImage2D", gl.TexImage2D);
  load_one(loader, "glPixelStorei", gl.PixelStorei);
  load_one(loader, "glReadPixels", gl.ReadPixels);
  load_one(loader, "glReadBuffer", gl.ReadBuffer);
  load_one(loader, "glViewport", gl.Viewport);
  load_one(loader, "glClearColor", gl.ClearColor);
  load_one(loader, "glClear", gl.Clear);
  load_one(loader, "glFinish", gl.Finish);
  return gl;
}

GlTexture::~GlTexture() {
  if (id_ != 0) gl_->DeleteTextures(1, &id_);
}

void GlTexture::upload(const Image8& image) {
  static_assert(sizeof(Rgb8) == 3, "Image8 pixels are tightly packed RGB");
  if (id_ == 0) {
    gl_->GenTextures(1, &id_);
    gl_->BindTexture(GL_TEXTURE_2D, id_);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  gl_->BindTexture(GL_TEXTURE_2D, id_);
  gl_->PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // RGB rows are not 4-byte multiples
  gl_->TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                  image.pixels.data());
}

Image8 read_back(const GlFunctions& gl, int width, int height) {
  Image8 bottom_up(width, height);
  gl.Finish();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.pixels.data());
  Image8 top_down(width, height);
  const std::size_t row = std::size_t(width) * sizeof(Rgb8);
  for (int y = 0; y < height; ++y) {
    std::memcpy(&top_down.at(0, y), &bottom_up.at(0, height - 1 - y), row);
  }
  return top_down;
}

void begin_gl_frame(const GlFunctions& gl, int width, int height, float r, float g, float b) {
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(r, g, b, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
}

}  // namespace cgw::gui
