// The shading peers: OpenGL (llvmpipe through OSMesa) lights and shades the scene itself.
//  1. an off-screen context of the image size: unsigned RGBA colour (16 bits per channel by
//     default, `color-bits`), 24-bit depth; no sRGB anywhere in GL: the buffer holds linear
//     values, read back as value / (2^bits - 1), and Frame::image() encodes them as for ours;
//  2. the same pixels as the `gl` visibility peer (gl_peer.cpp): glClipControl(GL_UPPER_LEFT),
//     GL's projection from the view's, each polygon's vertices in eye space, GL_LESS, polygons in
//     id order, each split by geometry/triangulate.h as the surface buffer splits it (called on
//     the world vertices, as the buffer does, so a quad is cut on the same diagonal);
//  3. the lights in eye space (the modelview is the identity): a point or spot light at w = 1, a
//     directional one at w = 0 pointing TOWARD the light; GL_AMBIENT 0 and GL_DIFFUSE =
//     GL_SPECULAR = Ip (GL does not clamp light colours: Ip > 1 is drawn as given); the scene's
//     Ia as GL_LIGHT_MODEL_AMBIENT; GL_SPOT_CUTOFF / GL_SPOT_EXPONENT; c0, c1, c2 as GL's
//     constant, linear and quadratic attenuation;
//  4. materials: Ka, Kd, Ks, n, E as GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_SHININESS,
//     GL_EMISSION (Ks = 0 under illumination lambert); two-sided lighting
//     (GL_LIGHT_MODEL_TWO_SIDE: a back face is lit with its normal reversed, as our normals are
//     turned towards the eye) and a local viewer (V per vertex toward the eye; for an
//     orthographic camera V = +z, as ours);
//  5. gl-flat: glShadeModel(GL_FLAT), each triangle given its plane normal at every vertex;
//     gl-gouraud: GL_SMOOTH, the vertex normals as given (GL_NORMALIZE);
//     gl-blinn-glsl: a vertex shader passing eye-space position and normal, a fragment shader
//     evaluating the notes' equation with Blinn's halfway vector at every pixel;
//  6. read back colour; alpha says which pixels GL covered (cleared to 0, drawn as 1); pixels
//     it did not cover keep the scene's background. GL does not say which lights reached a
//     pixel (`lights` stay 0); the counters give what was submitted: vertices lit (fixed
//     function), triangles (gl-flat), pixels covered (gl-blinn-glsl).
// Where GL's equation is not ours, and the peers cannot agree:
//  - GL_FLAT takes the colour GL lit at the provoking vertex (the LAST vertex of each
//    triangle, GL_LAST_VERTEX_CONVENTION), not at the polygon's centroid as `flat` does: the two
//    agree only where light and view do not vary over a polygon (directional lights, Lambert),
//    and a polygon of more than three vertices gets one colour per triangle;
//  - GL's attenuation is 1 / (c0 + c1 d + c2 d^2) without our min(..., 1): the fixed-function
//    peers agree only where that is <= 1 (c0 >= 1 does it); the GLSL peer has the min;
//  - GL_SHININESS and GL_SPOT_EXPONENT lie in [0, 128] and GL has GL_MAX_LIGHTS (8) lights: the
//    fixed-function peers refuse scenes beyond (AlgorithmError); the GLSL one takes any n and up
//    to kMaxShaderLights lights;
//  - fixed-function lighting is Blinn's (N.H)^n: illumination phong is refused (UsageError);
//    gl-blinn-glsl draws illumination blinn only;
//  - single precision throughout, and an 8- or 16-bit colour buffer.
// Textured pixels: the fixed-function peers multiply GL's colour by the texture stage's texel
// (GL_MODULATE after interpolation, as `flat` and `gouraud` do); gl-blinn-glsl, whose texel would
// replace Ka and Kd inside the equation, refuses textured scenes.
#include "gl/gl_shading_peer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/triangulate.h"
#include "gl/gl_program.h"
#include "gl/osmesa_context.h"
#include "transparency/composite.h"
#include "visibility/visibility_algorithm.h"

namespace cgw::gl {
namespace {

constexpr int kDepthBits = 24;
constexpr double kMaxFixedFunctionPower = 128.0;  // GL_SHININESS and GL_SPOT_EXPONENT: [0, 128]
constexpr int kMaxShaderLights = 16;              // the GLSL peer's uniform arrays
constexpr GLfloat kNoSpotCutoff = 180.0f;         // GL's "not a spot light"
constexpr float kShaderNotASpot = -2.0f;          // below every cosine: the shader's "no cone"
constexpr int kDefaultThreads = 2;

using ClipControlFn = void (*)(GLenum, GLenum);
constexpr GLenum kUpperLeft = 0x8CA2;         // GL_UPPER_LEFT
constexpr GLenum kNegativeOneToOne = 0x935E;  // GL_NEGATIVE_ONE_TO_ONE

const OptionSpec kColorBitsOption{
    "color-bits",
    "bits per channel of GL's colour buffer (linear, unsigned normalised)",
    "16",
    {"16", "8"}};

enum class Method { flat, gouraud, blinn_glsl };
// gl-blinn-glsl's `blend`: none, or the transparency models drawn with GL's blending.
enum class Blend { none, interpolated, filtered };

std::string method_name(Method m) {
  switch (m) {
    case Method::flat:
      return "gl-flat";
    case Method::gouraud:
      return "gl-gouraud";
    case Method::blinn_glsl:
      return "gl-blinn-glsl";
  }
  return "gl";
}

std::array<GLfloat, 4> rgba(const glm::dvec3& c, double a = 1.0) {
  return {static_cast<GLfloat>(c.x), static_cast<GLfloat>(c.y), static_cast<GLfloat>(c.z),
          static_cast<GLfloat>(a)};
}

glm::dvec3 newell_normal_of(const std::vector<glm::dvec3>& v) {
  glm::dvec3 n(0.0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const glm::dvec3& a = v[i];
    const glm::dvec3& b = v[(i + 1) % v.size()];
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double length = glm::length(n);
  return length > 0 ? n / length : glm::dvec3(0.0, 0.0, 1.0);
}

// A light in eye space, in GL's terms.
struct EyeLight {
  glm::dvec4 position{0.0};  // w = 0: the direction TOWARD the light
  glm::dvec3 intensity{0.0};
  glm::dvec3 attenuation{1.0, 0.0, 0.0};
  glm::dvec3 spot_direction{0.0};  // where the light travels
  bool spot = false;
  double spot_cutoff_deg = 180.0;
  double spot_exponent = 0.0;
};

EyeLight eye_light(const glm::dmat4& view, const Light& l) {
  const glm::dmat3 rotation(view);
  EyeLight e;
  e.intensity = l.intensity;
  if (l.kind == LightKind::directional) {
    e.position = glm::dvec4(rotation * -l.direction, 0.0);
    return e;
  }
  e.position = view * glm::dvec4(l.position, 1.0);
  e.attenuation = {l.c0, l.c1, l.c2};
  if (l.kind == LightKind::spot) {
    e.spot = true;
    e.spot_direction = rotation * l.direction;
    e.spot_cutoff_deg = l.spot_cutoff_deg;
    e.spot_exponent = l.spot_exponent;
  }
  return e;
}

// An OSMesa context whose colour buffer has 8 or 16 bits per channel (OsMesaContext's is 8).
class ColourContext {
 public:
  ColourContext(int width, int height, int bits)
      : width_(width),
        height_(height),
        bits_(bits),
        rgba8_(bits == 8 ? std::size_t(width) * std::size_t(height) * 4 : 0),
        rgba16_(bits == 16 ? std::size_t(width) * std::size_t(height) * 4 : 0) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, kDepthBits, 0, 0, nullptr);
    if (context_ == nullptr)
      throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
    make_current();
  }
  ~ColourContext() { OSMesaDestroyContext(context_); }
  ColourContext(const ColourContext&) = delete;
  ColourContext& operator=(const ColourContext&) = delete;

  void make_current() {
    void* buffer =
        bits_ == 8 ? static_cast<void*>(rgba8_.data()) : static_cast<void*>(rgba16_.data());
    if (!OSMesaMakeCurrent(context_, buffer, bits_ == 8 ? GL_UNSIGNED_BYTE : GL_UNSIGNED_SHORT,
                           width_, height_)) {
      throw std::runtime_error("OSMesa: cannot make a " + std::to_string(bits_) +
                               "-bit context current at " + std::to_string(width_) + "x" +
                               std::to_string(height_));
    }
  }
  bool fits(int width, int height, int bits) const {
    return width == width_ && height == height_ && bits == bits_;
  }
  // Channel c of buffer pixel k, in [0, 1].
  float channel(std::size_t k, int c) const {
    const std::size_t at = k * 4 + std::size_t(c);
    return bits_ == 8 ? float(rgba8_[at]) / 255.0f : float(rgba16_[at]) / 65535.0f;
  }

  GLuint program = 0;  // the GLSL peer's, made once per context

 private:
  OSMesaContext context_ = nullptr;
  int width_ = 0, height_ = 0, bits_ = 8;
  std::vector<std::uint8_t> rgba8_;
  std::vector<std::uint16_t> rgba16_;
};

// ---- The GLSL peer's program (GLSL 1.30, compatibility: gl_Vertex, ftransform()). ----

constexpr const char* kVertexShader = R"(#version 130
out vec3 eye_position;
out vec3 eye_normal;
flat out vec4 kd_n;       // Kd, exponent n
flat out vec3 ka;
flat out vec3 ks;
flat out vec3 emission;
void main() {
  vec4 p = gl_ModelViewMatrix * gl_Vertex;  // the identity: vertices come in eye space
  eye_position = p.xyz / p.w;
  eye_normal = gl_NormalMatrix * gl_Normal;  // as given: renormalised per pixel
  kd_n = gl_MultiTexCoord0;
  ka = gl_MultiTexCoord1.xyz;
  ks = gl_MultiTexCoord2.xyz;
  emission = gl_MultiTexCoord3.xyz;
  gl_Position = ftransform();  // invariant with fixed function: the gl peer's pixels
}
)";

// I = E + Ia Ka + sum_i f(d_i) S_i Ip_i [Kd (L.N) + Ks (N.H)^n], spec only where L.N > 0,
// f(d) = min(1 / (c0 + c1 d + c2 d^2), 1), S_i = cos^e inside the cone, 0 outside.
constexpr const char* kFragmentShader = R"(#version 130
const int kMaxLights = 16;
uniform int light_count;
uniform vec4 light_position[kMaxLights];    // eye space; w = 0: unit direction toward the light
uniform vec3 light_intensity[kMaxLights];
uniform vec3 light_attenuation[kMaxLights]; // c0, c1, c2
uniform vec3 light_spot_direction[kMaxLights];
uniform float light_spot_cos_cutoff[kMaxLights];  // below -1: not a spot light
uniform float light_spot_exponent[kMaxLights];
uniform vec3 scene_ambient;
uniform bool local_viewer;
in vec3 eye_position;
in vec3 eye_normal;
flat in vec4 kd_n;
flat in vec3 ka;
flat in vec3 ks;
flat in vec3 emission;
void main() {
  vec3 n = normalize(eye_normal);
  if (!gl_FrontFacing) n = -n;  // two-sided: the side that is seen
  vec3 v = local_viewer ? normalize(-eye_position) : vec3(0.0, 0.0, 1.0);
  vec3 c = emission + scene_ambient * ka;
  for (int i = 0; i < light_count; ++i) {
    vec3 l;
    float f = 1.0;
    if (light_position[i].w == 0.0) {
      l = light_position[i].xyz;
    } else {
      vec3 d = light_position[i].xyz - eye_position;
      float dist = length(d);
      if (dist == 0.0) continue;
      l = d / dist;
      vec3 a = light_attenuation[i];
      f = min(1.0 / (a.x + a.y * dist + a.z * dist * dist), 1.0);
      if (light_spot_cos_cutoff[i] >= -1.0) {
        float s = dot(-l, light_spot_direction[i]);
        if (s < light_spot_cos_cutoff[i]) continue;
        if (light_spot_exponent[i] != 0.0) f *= pow(s, light_spot_exponent[i]);
      }
    }
    float diffuse = dot(l, n);
    if (f <= 0.0 || diffuse <= 0.0) continue;
    vec3 term = kd_n.rgb * diffuse;
    vec3 h = l + v;
    float h_length = length(h);
    if (h_length > 0.0) {
      float base = dot(n, h) / h_length;
      if (base > 0.0) term += ks * pow(base, kd_n.a);
    }
    c += f * light_intensity[i] * term;
  }
  gl_FragColor = vec4(c, 1.0);  // clamped only by the fixed-point buffer
}
)";

GLuint link_blinn_program() {
  return link_program(kVertexShader, kFragmentShader, "gl-blinn-glsl");
}

// ---- The peer. ----

class GlShading final : public ShadingMethod {
 public:
  GlShading(Method method, int bits, Blend blend = Blend::none)
      : method_(method), bits_(bits), blend_(blend) {}

  ShadedFrame shade(const ShadingContext& c) const override {
    const std::string name = method_name(method_);
    const bool specular = check_model(c, name);
    check_scene(c, name, specular);

    const int w = c.visible.width, h = c.visible.height;
    if (!context_ || !context_->fits(w, h, bits_))
      context_ = std::make_unique<ColourContext>(w, h, bits_);
    context_->make_current();
    set_up_frame(c, w, h);
    if (blend_ != Blend::none) {
      // Painting with blending, as the transparency stage's depth-sorted order does: no depth
      // test, polygons far to near (draw()), the background as the first destination.
      glDisable(GL_DEPTH_TEST);
      const glm::dvec3 bg(c.scene.image.background);
      glClearColor(GLclampf(bg.x), GLclampf(bg.y), GLclampf(bg.z), 0.0f);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    if (method_ == Method::blinn_glsl) {
      set_up_shader(c);
    } else {
      set_up_fixed_function(c);
    }
    ShadedFrame f = blank_shaded_frame(c);
    const std::uint64_t vertices = draw(c, specular);
    glFinish();
    if (method_ == Method::blinn_glsl) shader_functions().use_program(0);
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
      throw std::runtime_error(name + ": OpenGL error " + std::to_string(error) + " (" +
                               renderer() + ")");
    }
    read_back(c, f);
    if (method_ == Method::flat) f.polygons_lit = vertices / 3;  // GL colours each triangle once
    if (method_ != Method::blinn_glsl) f.vertices_lit = vertices;
    return f;
  }

 private:
  // Whether the model has a specular term; refuses the models GL's equation is not.
  bool check_model(const ShadingContext& c, const std::string& name) const {
    const std::string& model = c.illumination_name;
    if (method_ == Method::blinn_glsl) {
      if (model != "blinn") {
        throw UsageError(name +
                         " evaluates Blinn's model (N.H)^n only; use illumination blinn (got '" +
                         model + "')");
      }
      return true;
    }
    if (model != "blinn" && model != "lambert") {
      throw UsageError(
          name +
          ": GL's fixed-function lighting is Blinn's (N.H)^n; use illumination blinn, or "
          "lambert (drawn without its specular term) (got '" +
          model + "')");
    }
    return model == "blinn";
  }

  // The scene's limits in GL terms: lights, powers, textures.
  void check_scene(const ShadingContext& c, const std::string& name, bool specular) const {
    const std::size_t lights = c.lighting.lights.size();
    if (method_ == Method::blinn_glsl) {
      if (lights > std::size_t(kMaxShaderLights)) {
        throw AlgorithmError(name + ": at most " + std::to_string(kMaxShaderLights) +
                             " lights, the scene has " + std::to_string(lights));
      }
      if (c.textured != nullptr && std::any_of(c.textured->begin(), c.textured->end(),
                                               [](std::uint8_t t) { return t != 0; })) {
        throw AlgorithmError(
            name +
            ": textured polygons are not drawn (a texel replaces Ka and Kd inside the "
            "equation); use gl-gouraud or phong");
      }
      return;
    }
    for (const Light& l : c.lighting.lights) {
      if (l.kind == LightKind::spot && l.spot_exponent > kMaxFixedFunctionPower) {
        throw AlgorithmError(name + ": GL_SPOT_EXPONENT lies in [0, 128]; " + l.origin + " has " +
                             std::to_string(l.spot_exponent) + " (gl-blinn-glsl takes any)");
      }
    }
    if (!specular) return;
    for (const ScreenPolygon& sp : c.screen.polygons) {
      const Reflectance r = polygon_reflectance(c.scene, c.scene.polygons[sp.id - 1]);
      const bool shiny = r.ks.x > 0 || r.ks.y > 0 || r.ks.z > 0;
      if (shiny && r.exponent > kMaxFixedFunctionPower) {
        throw AlgorithmError(name + ": GL_SHININESS lies in [0, 128]; polygon " +
                             std::to_string(sp.id) + " (" + c.scene.polygons[sp.id - 1].origin +
                             ") has n = " + std::to_string(r.exponent) +
                             " (gl-blinn-glsl takes any)");
      }
    }
  }

  // Steps 1-2: the buffers, the window origin, the projection.
  static void set_up_frame(const ShadingContext& c, int w, int h) {
    static const auto clip_control =
        reinterpret_cast<ClipControlFn>(OSMesaGetProcAddress("glClipControl"));
    if (clip_control == nullptr) {
      throw std::runtime_error("gl shading: this OpenGL (" + renderer() +
                               ") lacks glClipControl (GL 4.5)");
    }
    clip_control(kUpperLeft, kNegativeOneToOne);
    glViewport(0, 0, w, h);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(glm::value_ptr(c.screen.view.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();  // vertices and lights are given in eye space
  }

  // Steps 3-5 for the fixed-function peers.
  void set_up_fixed_function(const ShadingContext& c) const {
    GLint max_lights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    const std::size_t n = c.lighting.lights.size();
    if (n > std::size_t(max_lights)) {
      throw AlgorithmError(method_name(method_) + ": GL has " + std::to_string(max_lights) +
                           " lights (GL_MAX_LIGHTS), the scene " + std::to_string(n) +
                           " (gl-blinn-glsl takes " + std::to_string(kMaxShaderLights) + ")");
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glDisable(GL_COLOR_MATERIAL);
    glShadeModel(method_ == Method::flat ? GL_FLAT : GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER,
                  c.scene.camera.projection == Projection::perspective ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, rgba(c.lighting.ambient).data());
    const std::array<GLfloat, 4> none{0, 0, 0, 1};
    for (GLint i = 0; i < max_lights; ++i) glDisable(GLenum(GL_LIGHT0 + i));
    for (std::size_t i = 0; i < n; ++i) {
      const GLenum light = GLenum(GL_LIGHT0 + i);
      const EyeLight e = eye_light(c.screen.view.view, c.lighting.lights[i]);
      glEnable(light);
      glLightfv(light, GL_AMBIENT, none.data());
      glLightfv(light, GL_DIFFUSE, rgba(e.intensity).data());
      glLightfv(light, GL_SPECULAR, rgba(e.intensity).data());
      const std::array<GLfloat, 4> position{GLfloat(e.position.x), GLfloat(e.position.y),
                                            GLfloat(e.position.z), GLfloat(e.position.w)};
      glLightfv(light, GL_POSITION, position.data());
      glLightf(light, GL_CONSTANT_ATTENUATION, GLfloat(e.attenuation.x));
      glLightf(light, GL_LINEAR_ATTENUATION, GLfloat(e.attenuation.y));
      glLightf(light, GL_QUADRATIC_ATTENUATION, GLfloat(e.attenuation.z));
      glLightfv(light, GL_SPOT_DIRECTION, rgba(e.spot_direction).data());
      glLightf(light, GL_SPOT_CUTOFF, e.spot ? GLfloat(e.spot_cutoff_deg) : kNoSpotCutoff);
      glLightf(light, GL_SPOT_EXPONENT, GLfloat(e.spot_exponent));
    }
  }

  // Steps 3-5 for the GLSL peer: the program and its uniforms.
  void set_up_shader(const ShadingContext& c) const {
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    if (context_->program == 0) context_->program = link_blinn_program();
    const ShaderFunctions& gl = shader_functions();
    const GLuint program = context_->program;
    gl.use_program(program);
    const std::size_t n = c.lighting.lights.size();
    std::vector<GLfloat> position, intensity, attenuation, spot_direction, spot_cos, spot_exponent;
    for (const Light& l : c.lighting.lights) {
      const EyeLight e = eye_light(c.screen.view.view, l);
      for (int k = 0; k < 4; ++k) position.push_back(GLfloat(e.position[k]));
      for (int k = 0; k < 3; ++k) {
        intensity.push_back(GLfloat(e.intensity[k]));
        attenuation.push_back(GLfloat(e.attenuation[k]));
        spot_direction.push_back(GLfloat(e.spot_direction[k]));
      }
      spot_cos.push_back(e.spot ? GLfloat(std::cos(glm::radians(e.spot_cutoff_deg)))
                                : kShaderNotASpot);
      spot_exponent.push_back(GLfloat(e.spot_exponent));
    }
    const auto at = [&](const char* uniform) { return gl.uniform_location(program, uniform); };
    const GLsizei count = GLsizei(n);
    gl.uniform1i(at("light_count"), count);
    if (n > 0) {
      gl.uniform4fv(at("light_position"), count, position.data());
      gl.uniform3fv(at("light_intensity"), count, intensity.data());
      gl.uniform3fv(at("light_attenuation"), count, attenuation.data());
      gl.uniform3fv(at("light_spot_direction"), count, spot_direction.data());
      gl.uniform1fv(at("light_spot_cos_cutoff"), count, spot_cos.data());
      gl.uniform1fv(at("light_spot_exponent"), count, spot_exponent.data());
    }
    const std::array<GLfloat, 4> ambient = rgba(c.lighting.ambient);
    gl.uniform3fv(at("scene_ambient"), 1, ambient.data());
    gl.uniform1i(at("local_viewer"), c.scene.camera.projection == Projection::perspective ? 1 : 0);
  }

  // The polygon's material: GL's material state, or the shader's per-vertex inputs.
  void set_material(const Reflectance& r, bool specular) const {
    const glm::dvec3 ks = specular ? r.ks : glm::dvec3(0.0);
    if (method_ == Method::blinn_glsl) {
      const ShaderFunctions& gl = shader_functions();
      gl.multi_tex_coord4d(GL_TEXTURE0, r.kd.x, r.kd.y, r.kd.z, r.exponent);
      gl.multi_tex_coord4d(GL_TEXTURE1, r.ka.x, r.ka.y, r.ka.z, 0.0);
      gl.multi_tex_coord4d(GL_TEXTURE2, ks.x, ks.y, ks.z, 0.0);
      gl.multi_tex_coord4d(GL_TEXTURE3, r.emission.x, r.emission.y, r.emission.z, 0.0);
      return;
    }
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, rgba(r.ka).data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, rgba(r.kd).data());  // alpha 1: marks coverage
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, rgba(ks).data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, rgba(r.emission).data());
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS,
                GLfloat(std::min(r.exponent, kMaxFixedFunctionPower)));
  }

  // Every polygon the pipeline kept, in id order; returns the vertices submitted.
  std::uint64_t draw(const ShadingContext& c, bool specular) const {
    const glm::dmat3 rotation(c.screen.view.view);
    std::uint64_t vertices = 0;
    std::vector<const ScreenPolygon*> order;
    for (const ScreenPolygon& sp : c.screen.polygons) order.push_back(&sp);
    if (blend_ != Blend::none) {  // far to near by the farthest depth, as depth-sorted
      std::stable_sort(order.begin(), order.end(),
                       [](const ScreenPolygon* a, const ScreenPolygon* b) {
                         return a->z_max != b->z_max ? a->z_max > b->z_max : a->id < b->id;
                       });
    }
    glBegin(GL_TRIANGLES);
    for (const ScreenPolygon* spp : order) {
      const ScreenPolygon& sp = *spp;
      const Polygon& p = c.scene.polygons[sp.id - 1];
      if (blend_ != Blend::none) {
        glEnd();  // blend state changes between primitives only
        set_blending(c.scene, sp.id);
        glBegin(GL_TRIANGLES);
      }
      set_material(polygon_reflectance(c.scene, p), specular);
      const glm::dvec3 face = newell_normal_of(sp.eye_vertices);
      const bool face_normals = method_ == Method::flat || p.normals.empty();
      for (const Triangle& t : triangulate_polygon(p.vertices)) {
        for (std::size_t k : t) {
          const glm::dvec3 n = face_normals ? face : rotation * p.normals[k];
          glNormal3d(n.x, n.y, n.z);
          const glm::dvec3& v = sp.eye_vertices[k];
          glVertex3d(v.x, v.y, v.z);
          ++vertices;
        }
      }
    }
    glEnd();
    glDisable(GL_BLEND);
    return vertices;
  }

  // Step 6: GL's colours where it covered a pixel (row j of the buffer is our row j with the
  // upper-left origin), the background elsewhere.
  void read_back(const ShadingContext& c, ShadedFrame& f) const {
    const int w = f.width, h = f.height;
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const std::size_t src = std::size_t(j) * std::size_t(w) + std::size_t(i);
        if (context_->channel(src, 3) == 0.0f) continue;
        const std::size_t k = c.visible.index(i, j);
        f.color[k] = {context_->channel(src, 0), context_->channel(src, 1),
                      context_->channel(src, 2)};
        if (c.textured && (*c.textured)[k]) f.color[k] *= (*c.texel)[k];  // GL_MODULATE
        if (method_ == Method::blinn_glsl) ++f.pixels_lit;
      }
    }
  }

  // With blending: a transparent polygon mixes with what is drawn behind it, by the notes'
  // formulas as blend factors with a constant colour: interpolated C = (1 - Kt) src + Kt dst,
  // filtered C = src + (Kt Ct) dst; an opaque one replaces it.
  void set_blending(const Scene& scene, PolygonId id) const {
    const glm::dvec3 kt = transmission_of(scene, id);
    if (is_opaque(scene, id)) {
      glDisable(GL_BLEND);
      return;
    }
    static const auto blend_color = gl_function<PFNGLBLENDCOLORPROC>("glBlendColor");
    const glm::dvec3 k = blend_ == Blend::filtered ? kt * filter_colour_of(scene, id) : kt;
    glEnable(GL_BLEND);
    blend_color(GLclampf(k.x), GLclampf(k.y), GLclampf(k.z), 0.0f);  // alpha: stays 1 where drawn
    glBlendFunc(blend_ == Blend::filtered ? GL_ONE : GL_ONE_MINUS_CONSTANT_COLOR,
                GL_CONSTANT_COLOR);
  }

  Method method_;
  int bits_;
  Blend blend_;
  mutable std::unique_ptr<ColourContext> context_;  // reused across repeats of one frame
};

ShadingInfo gl_info(Method method, std::string summary) {
  ShadingInfo info;
  info.name = method_name(method);
  info.summary = std::move(summary);
  info.needs_surface = false;  // GL rasterises and interpolates for itself
  info.independent_peer = true;
  info.options = {kColorBitsOption};
  if (method == Method::blinn_glsl) {
    info.options.push_back({"blend",
                            "none; or interpolated / filtered: transparent polygons drawn far to "
                            "near (by their farthest "
                            "depth, no depth test) with GL's blending, the peer of --transparency "
                            "MODEL:order=depth-sorted",
                            "none",
                            {"none", "interpolated", "filtered"}});
  }
  info.create = [method](const OptionValues& o) {
    const auto b = o.find("blend");
    const Blend blend = b == o.end() || b->second == "none" ? Blend::none
                        : b->second == "filtered"           ? Blend::filtered
                                                            : Blend::interpolated;
    return std::make_unique<GlShading>(method, o.at(kColorBitsOption.name) == "8" ? 8 : 16, blend);
  };
  return info;
}

}  // namespace

ShadingInfo gl_flat_shading_info() {
  return gl_info(Method::flat,
                 "OpenGL fixed-function lighting, GL_FLAT: the colour lit at each triangle's last "
                 "vertex; the independent peer of flat");
}

ShadingInfo gl_gouraud_shading_info() {
  return gl_info(Method::gouraud,
                 "OpenGL fixed-function lighting, GL_SMOOTH: lit per vertex, interpolated; the "
                 "independent peer of gouraud");
}

ShadingInfo gl_blinn_glsl_shading_info() {
  return gl_info(Method::blinn_glsl,
                 "OpenGL GLSL Blinn-Phong per pixel (illumination blinn only); the "
                 "independent peer of phong");
}

void register_gl_shading_peer() {
  ShadingRegistry& registry = ShadingRegistry::instance();
  if (registry.find("gl-flat") != nullptr) return;
  set_llvmpipe_threads(kDefaultThreads);
  registry.add(gl_flat_shading_info());
  registry.add(gl_gouraud_shading_info());
  registry.add(gl_blinn_glsl_shading_info());
}

}  // namespace cgw::gl
