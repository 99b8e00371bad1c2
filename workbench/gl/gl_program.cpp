#include "gl/gl_program.h"

#include <array>

namespace cgw::gl {

std::string renderer() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name != nullptr ? name : "unknown renderer";
}

const ShaderFunctions& shader_functions() {
  static const ShaderFunctions f;
  return f;
}

namespace {
GLuint compile(GLenum kind, const char* source, const std::string& owner) {
  const ShaderFunctions& gl = shader_functions();
  const GLuint shader = gl.create_shader(kind);
  gl.shader_source(shader, 1, &source, nullptr);
  gl.compile_shader(shader);
  GLint ok = GL_FALSE;
  gl.get_shader_iv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<GLchar, 4096> log{};
    gl.get_shader_log(shader, GLsizei(log.size()), nullptr, log.data());
    gl.delete_shader(shader);
    throw std::runtime_error(owner + ": " + renderer() + " did not compile the " +
                             (kind == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader: " + log.data());
  }
  return shader;
}
}  // namespace

GLuint link_program(const char* vertex_source, const char* fragment_source,
                    const std::string& owner) {
  const ShaderFunctions& gl = shader_functions();
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source, owner);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_source, owner);
  const GLuint program = gl.create_program();
  gl.attach_shader(program, vertex);
  gl.attach_shader(program, fragment);
  gl.link_program(program);
  gl.delete_shader(vertex);
  gl.delete_shader(fragment);
  GLint ok = GL_FALSE;
  gl.get_program_iv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<GLchar, 4096> log{};
    gl.get_program_log(program, GLsizei(log.size()), nullptr, log.data());
    throw std::runtime_error(owner + ": " + renderer() +
                             " did not link the program: " + log.data());
  }
  return program;
}

}  // namespace cgw::gl
