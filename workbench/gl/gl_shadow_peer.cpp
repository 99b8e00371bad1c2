// gl-shadow-map: the shadow z-buffer as OpenGL does it, to set beside shadow-zbuffer.
//  1. The depth map: the scene drawn from the light's view (shadow/light_views.h, the same
//     camera as shadow-zbuffer's) into a resolution x resolution 24-bit depth buffer, with
//     glPolygonOffset(factor, units) as the bias, copied into a depth texture
//     (glCopyTexImage2D) compared by the texture unit (GL_COMPARE_REF_TO_TEXTURE, GL_LEQUAL,
//     GL_NEAREST: no filtering, as pcf=1).
//  2. A screen-space shadow mask: the scene drawn again from the camera, as the gl peer draws it
//     (glClipControl upper-left, GL_LESS, id order), with a fragment shader that looks the
//     fragment up in the depth texture (sampler2DShadow) and writes what it says (1 lit, 0 in
//     shadow) per light, with the id the light's texel saw (an id map drawn beside the depth
//     map: the low 16 bits of the polygon id as its colour); read back.
//  3. A query at a point answers from the mask at the pixel the point projects to: exact at the
//     pixel centres the per-pixel shading methods ask at, nearest pixel for a vertex or centroid.
// The bias in GL's terms: our constant bias b (world units) is `units` = b / ((far - near) r)
// with r the step GL applies per unit (kDepthStep; the light's orthographic depth is linear in
// distance); our slope bias s (texels x tan theta) is `factor` = s, GL's depth slope being the
// larger of its x and y slopes per texel where ours is the whole gradient (up to sqrt 2 more):
// where the two disagree is a property of the two formulas, counted, not a bug.
// A directional light has one orthographic map; a point light the same cube of six as ours, one
// mask pass per face drawing the fragments that face holds. A point light's maps are
// perspective, where window depth is not linear in distance and glPolygonOffset's units cannot
// carry a bias in world units: there the mask shader applies it, as a shadow-mapping shader
// does, moving the fragment's depth b towards the light before the texture unit compares
// (d - b <= d(texel), the same inequality as shadow-zbuffer's); the slope bias stays
// glPolygonOffset's factor.
#include "gl/gl_shadow_peer.h"

#include <GL/osmesa.h>

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <memory>
#include <vector>

#include "geometry/triangulate.h"
#include "gl/gl_program.h"
#include "shadow/light_views.h"
#include "visibility/visibility_algorithm.h"

namespace cgw::gl {
namespace {

using ClipControlFn = void (*)(GLenum, GLenum);
constexpr GLenum kUpperLeft = 0x8CA2;         // GL_UPPER_LEFT
constexpr GLenum kNegativeOneToOne = 0x935E;  // GL_NEGATIVE_ONE_TO_ONE
// r, glPolygonOffset's step of `units`: llvmpipe applies 2^-23 per unit on its 24-bit buffer
// (measured: units for a bias of 0.1 at 2^-24 shadow exactly as our bias 0.2, on two scenes).
constexpr double kDepthStep = 2.0 / 16777216.0;

constexpr const char* kMaskVertexShader = R"(#version 130
uniform mat4 eye_to_light_eye;
uniform mat4 light_projection;
uniform mat4 eye_to_world;
out vec4 light_clip;
out vec3 light_eye;
out vec3 world;
void main() {
  vec4 le = eye_to_light_eye * gl_Vertex;  // vertices come in the camera's eye space
  light_eye = le.xyz;
  light_clip = light_projection * le;
  world = (eye_to_world * gl_Vertex).xyz;
  gl_Position = ftransform();
}
)";

// The light's window: x right, y down (its map was drawn with the upper-left origin), depth
// (ndc + 1) / 2; the texture unit compares that depth with the stored one.
// Green and blue carry the id the light's texel saw (its low 16 bits), so that a shadow can be
// told from a surface shadowing itself.
// A point light's cube: this pass draws only the fragments whose offset from the light is largest
// along this face's axis (the rule of light_view_of(): x, then y, then z on ties).
constexpr const char* kMaskFragmentShader = R"(#version 130
uniform sampler2DShadow depth_map;
uniform sampler2D id_map;
uniform int face;  // -1: a directional light's one map
uniform vec3 light_position;
uniform mat4 light_projection;
uniform float depth_bias;  // world units, towards the light (perspective maps only)
in vec4 light_clip;
in vec3 light_eye;
in vec3 world;
void main() {
  if (face >= 0) {
    vec3 d = world - light_position;
    vec3 a = abs(d);
    int f = a.x >= a.y && a.x >= a.z ? (d.x >= 0.0 ? 0 : 1) : a.y >= a.z ? (d.y >= 0.0 ? 2 : 3) : (d.z >= 0.0 ? 4 : 5);
    if (f != face) discard;
  }
  vec3 ndc = light_clip.xyz / light_clip.w;
  vec3 coord = vec3(0.5 + 0.5 * ndc.x, 0.5 - 0.5 * ndc.y, 0.5 + 0.5 * ndc.z);
  if (depth_bias > 0.0) {  // the same point's depth, depth_bias nearer the light
    vec4 nearer = light_projection * vec4(light_eye.xy, light_eye.z + depth_bias, 1.0);
    coord.z = 0.5 + 0.5 * nearer.z / nearer.w;
  }
  float lit = texture(depth_map, coord);
  vec4 id = texture(id_map, coord.xy);
  gl_FragColor = vec4(lit, id.g, id.b, 1.0);
}
)";

class MaskContext {
 public:
  MaskContext() {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context_ == nullptr)
      throw std::runtime_error("gl-shadow-map: OSMesa cannot create a GL context");
  }
  ~MaskContext() { OSMesaDestroyContext(context_); }
  MaskContext(const MaskContext&) = delete;
  MaskContext& operator=(const MaskContext&) = delete;
  // The one context, drawn into buffers of different sizes in turn (its textures stay).
  std::vector<std::uint8_t>& bind(int width, int height) {
    buffer_.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("gl-shadow-map: OSMesa cannot make a " + std::to_string(width) +
                               "x" + std::to_string(height) + " buffer current");
    }
    static const auto clip_control =
        reinterpret_cast<ClipControlFn>(OSMesaGetProcAddress("glClipControl"));
    if (clip_control == nullptr)
      throw std::runtime_error("gl-shadow-map: " + renderer() + " lacks glClipControl");
    clip_control(kUpperLeft, kNegativeOneToOne);
    glViewport(0, 0, width, height);
    return buffer_;
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
};

// Every polygon, triangulated, its vertices through `to_eye` (GL's modelview stays the identity),
// its id's low 16 bits as its colour.
void draw_polygons(const Scene& scene, const glm::dmat4& to_eye) {
  glBegin(GL_TRIANGLES);
  for (const Polygon& p : scene.polygons) {
    glColor3ub(0, GLubyte((p.id >> 8) & 0xFF), GLubyte(p.id & 0xFF));
    for (const Triangle& t : triangulate_polygon(p.vertices)) {
      for (std::size_t k : t) {
        const glm::dvec4 v = to_eye * glm::dvec4(p.vertices[k], 1.0);
        glVertex3d(v.x, v.y, v.z);
      }
    }
  }
  glEnd();
}

class PreparedMask final : public PreparedShadows {
 public:
  PreparedMask(const Scene& scene, const ScreenScene& screen, const Lighting& lighting,
               int resolution, double bias, double slope_bias)
      : view_(screen.view) {
    MaskContext context;
    const int w = screen.width(), h = screen.height();
    const ShaderFunctions& gl = shader_functions();
    for (std::size_t li = 0; li < lighting.lights.size(); ++li) {
      const Light& l = lighting.lights[li];
      Mask mask{std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h), 1),
                std::vector<PolygonId>(std::size_t(w) * std::size_t(h), kBackgroundId)};
      const std::vector<LightView> views = light_views(scene, l);
      for (std::size_t face = 0; face < views.size(); ++face) {
        const LightView& light = views[face];
        const ViewTransform lv = make_view_transform(light.camera, resolution, resolution);
        // 1. The depth map, biased by glPolygonOffset, into a comparing depth texture.
        context.bind(resolution, resolution);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
        glDisable(GL_CULL_FACE);
        glEnable(GL_POLYGON_OFFSET_FILL);
        const bool perspective = light.camera.projection == Projection::perspective;
        const double units =
            perspective ? 0.0 : bias / ((light.camera.far - light.camera.near) * kDepthStep);
        glPolygonOffset(GLfloat(slope_bias), GLfloat(units));
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixd(glm::value_ptr(lv.projection));
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        draw_polygons(scene, lv.view);
        glDisable(GL_POLYGON_OFFSET_FILL);
        GLuint textures[2] = {0, 0};  // depth, ids
        glGenTextures(2, textures);
        const auto copy = [&](int unit, GLuint texture, GLint format) {
          gl.active_texture(GLenum(GL_TEXTURE0 + unit));
          glBindTexture(GL_TEXTURE_2D, texture);
          glCopyTexImage2D(GL_TEXTURE_2D, 0, GLenum(format), 0, 0, resolution, resolution, 0);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        };
        copy(1, textures[1], GL_RGBA8);
        copy(0, textures[0], GL_DEPTH_COMPONENT24);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        build.maps += 1;
        build.texels_written += std::uint64_t(resolution) * std::uint64_t(resolution);
        // 2. The mask from the camera.
        std::vector<std::uint8_t>& rgba = context.bind(w, h);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        const GLuint program =
            link_program(kMaskVertexShader, kMaskFragmentShader, "gl-shadow-map");
        gl.use_program(program);
        const glm::mat4 eye_to_light_eye(lv.view * glm::inverse(screen.view.view));
        const glm::mat4 light_projection(lv.projection);
        gl.uniform_matrix4fv(gl.uniform_location(program, "eye_to_light_eye"), 1, GL_FALSE,
                             glm::value_ptr(eye_to_light_eye));
        gl.uniform_matrix4fv(gl.uniform_location(program, "light_projection"), 1, GL_FALSE,
                             glm::value_ptr(light_projection));
        const GLfloat depth_bias = perspective ? GLfloat(bias) : 0.0f;
        gl.uniform1fv(gl.uniform_location(program, "depth_bias"), 1, &depth_bias);
        gl.uniform1i(gl.uniform_location(program, "depth_map"), 0);
        gl.uniform1i(gl.uniform_location(program, "id_map"), 1);
        const glm::mat4 eye_to_world(glm::inverse(screen.view.view));
        gl.uniform_matrix4fv(gl.uniform_location(program, "eye_to_world"), 1, GL_FALSE,
                             glm::value_ptr(eye_to_world));
        gl.uniform1i(gl.uniform_location(program, "face"),
                     l.kind == LightKind::directional ? -1 : GLint(face));
        const glm::vec3 light_position(l.position);
        gl.uniform3fv(gl.uniform_location(program, "light_position"), 1,
                      glm::value_ptr(light_position));
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixd(glm::value_ptr(screen.view.projection));
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        draw_polygons(scene, screen.view.view);
        glFinish();
        gl.use_program(0);
        gl.delete_program(program);
        glDeleteTextures(2, textures);
        if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
          throw std::runtime_error("gl-shadow-map: OpenGL error " + std::to_string(error) + " (" +
                                   renderer() + ")");
        }
        for (std::size_t k = 0; k < mask.lit.size(); ++k) {  // the pixels this face drew
          if (rgba[k * 4 + 3] == 0) continue;
          mask.lit[k] = rgba[k * 4] >= 128 ? 1 : 0;
          mask.occluder[k] = mask.lit[k]
                                 ? kBackgroundId
                                 : PolygonId(rgba[k * 4 + 1]) << 8 | PolygonId(rgba[k * 4 + 2]);
        }
      }
      masks_.push_back(std::move(mask));
    }
  }

  ShadowAnswer query(std::size_t light, const ShadowSample& s,
                     ShadowCounts& counts) const override {
    const glm::dvec3 w =
        clip_to_window(view_, view_.projection * view_.view * glm::dvec4(s.position, 1.0));
    const int i = std::clamp(int(std::floor(w.x)), 0, view_.width - 1);
    const int j = std::clamp(int(std::floor(w.y)), 0, view_.height - 1);
    ++counts.depth_compares;  // done by GL; one looked up here
    const std::size_t k = std::size_t(j) * std::size_t(view_.width) + std::size_t(i);
    return {double(masks_[light].lit[k]), masks_[light].occluder[k]};
  }

 private:
  struct Mask {
    std::vector<std::uint8_t> lit;    // per pixel: 1 lit, 0 in shadow
    std::vector<PolygonId> occluder;  // the id the light's texel saw (low 16 bits) where in shadow
  };
  ViewTransform view_;
  std::vector<Mask> masks_;  // by light
};

class GlShadowMap final : public ShadowMethod {
 public:
  GlShadowMap(int resolution, double bias, double slope_bias)
      : resolution_(resolution), bias_(bias), slope_bias_(slope_bias) {}
  std::unique_ptr<PreparedShadows> prepare(const Scene& scene, const ScreenScene& screen,
                                           const Lighting& lighting) const override {
    return std::make_unique<PreparedMask>(scene, screen, lighting, resolution_, bias_, slope_bias_);
  }

 private:
  int resolution_;
  double bias_, slope_bias_;
};

}  // namespace

ShadowInfo gl_shadow_map_info() {
  ShadowInfo info;
  info.name = "gl-shadow-map";
  info.summary =
      "OpenGL's shadow map (depth texture compare, glPolygonOffset, a cube for a point light); the "
      "peer of shadow-zbuffer";
  info.options = {
      {"resolution", "texels along each side of the depth map (16..4096)", "512", {}},
      {"bias",
       "constant depth bias in world units: glPolygonOffset's units for a directional light's "
       "map, the mask shader's for a point light's (0..10)",
       "0",
       {}},
      {"slope-bias",
       "glPolygonOffset's factor: texels of depth per texel of slope (0..100)",
       "0",
       {}}};
  info.create = [](const OptionValues& o) {
    return std::make_unique<GlShadowMap>(
        int(whole_number_option("gl-shadow-map", o, "resolution", 16, 4096)),
        number_option("gl-shadow-map", o, "bias", 0.0, 10.0),
        number_option("gl-shadow-map", o, "slope-bias", 0.0, 100.0));
  };
  return info;
}

void register_gl_shadow_peer() {
  ShadowRegistry& registry = ShadowRegistry::instance();
  if (registry.find("gl-shadow-map") == nullptr) registry.add(gl_shadow_map_info());
}

}  // namespace cgw::gl
