// What the GL peers that run shaders share: GL entry points looked up through OSMesa (a direct
// call would do too, but GL 2+ functions are not exported by every libOSMesa), GLSL programs
// compiled and linked with their log in the error, the renderer's name for messages.
#pragma once

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace cgw::gl {

std::string renderer();

template <class Fn>
Fn gl_function(const char* name) {
  const auto f = reinterpret_cast<Fn>(OSMesaGetProcAddress(name));
  if (f == nullptr)
    throw std::runtime_error(std::string("OpenGL (") + renderer() + ") lacks " + name);
  return f;
}

using MultiTexCoord4dFn = void (*)(GLenum, GLdouble, GLdouble, GLdouble, GLdouble);  // GL 1.3

struct ShaderFunctions {
  PFNGLCREATESHADERPROC create_shader = gl_function<PFNGLCREATESHADERPROC>("glCreateShader");
  PFNGLSHADERSOURCEPROC shader_source = gl_function<PFNGLSHADERSOURCEPROC>("glShaderSource");
  PFNGLCOMPILESHADERPROC compile_shader = gl_function<PFNGLCOMPILESHADERPROC>("glCompileShader");
  PFNGLGETSHADERIVPROC get_shader_iv = gl_function<PFNGLGETSHADERIVPROC>("glGetShaderiv");
  PFNGLGETSHADERINFOLOGPROC get_shader_log =
      gl_function<PFNGLGETSHADERINFOLOGPROC>("glGetShaderInfoLog");
  PFNGLDELETESHADERPROC delete_shader = gl_function<PFNGLDELETESHADERPROC>("glDeleteShader");
  PFNGLCREATEPROGRAMPROC create_program = gl_function<PFNGLCREATEPROGRAMPROC>("glCreateProgram");
  PFNGLATTACHSHADERPROC attach_shader = gl_function<PFNGLATTACHSHADERPROC>("glAttachShader");
  PFNGLLINKPROGRAMPROC link_program = gl_function<PFNGLLINKPROGRAMPROC>("glLinkProgram");
  PFNGLGETPROGRAMIVPROC get_program_iv = gl_function<PFNGLGETPROGRAMIVPROC>("glGetProgramiv");
  PFNGLGETPROGRAMINFOLOGPROC get_program_log =
      gl_function<PFNGLGETPROGRAMINFOLOGPROC>("glGetProgramInfoLog");
  PFNGLDELETEPROGRAMPROC delete_program = gl_function<PFNGLDELETEPROGRAMPROC>("glDeleteProgram");
  PFNGLUSEPROGRAMPROC use_program = gl_function<PFNGLUSEPROGRAMPROC>("glUseProgram");
  PFNGLGETUNIFORMLOCATIONPROC uniform_location =
      gl_function<PFNGLGETUNIFORMLOCATIONPROC>("glGetUniformLocation");
  PFNGLUNIFORM1IPROC uniform1i = gl_function<PFNGLUNIFORM1IPROC>("glUniform1i");
  PFNGLUNIFORM1FVPROC uniform1fv = gl_function<PFNGLUNIFORM1FVPROC>("glUniform1fv");
  PFNGLUNIFORM3FVPROC uniform3fv = gl_function<PFNGLUNIFORM3FVPROC>("glUniform3fv");
  PFNGLUNIFORM4FVPROC uniform4fv = gl_function<PFNGLUNIFORM4FVPROC>("glUniform4fv");
  PFNGLUNIFORMMATRIX4FVPROC uniform_matrix4fv =
      gl_function<PFNGLUNIFORMMATRIX4FVPROC>("glUniformMatrix4fv");
  PFNGLACTIVETEXTUREPROC active_texture = gl_function<PFNGLACTIVETEXTUREPROC>("glActiveTexture");
  MultiTexCoord4dFn multi_tex_coord4d = gl_function<MultiTexCoord4dFn>("glMultiTexCoord4d");
};

// Looked up once, in the first context made current.
const ShaderFunctions& shader_functions();

// A linked program from GLSL sources; std::runtime_error with the compiler's or linker's log,
// `owner` naming the peer.
GLuint link_program(const char* vertex_source, const char* fragment_source,
                    const std::string& owner);

}  // namespace cgw::gl
