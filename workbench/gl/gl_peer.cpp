// The OpenGL peer:
//  1. an off-screen context of the image size, RGBA8 + 24-bit depth + 8-bit stencil;
//  2. GL's own projection, clipping, rasterisation and depth test (GL_LESS; polygons drawn in
//     id order, so on an exact tie the first drawn, the lower id, stays, as in our rule);
//  3. each polygon's vertices in eye space (camera-relative, as engines draw large worlds),
//     triangulated, in the flat colour that encodes its id; the stencil counts fragments;
//  4. read back ids, depth and per-pixel fragment counts.
// What may differ from ours, and is measured, not hidden: GL's depth is 24-bit fixed point, its
// vertices are single precision, and its fill convention is the implementation's.
#include "gl/gl_peer.h"

#include <GL/osmesa.h>

#include <glm/gtc/type_ptr.hpp>
#include <memory>
#include <stdexcept>
#include <string>

#include "geometry/triangulate.h"
#include "gl/osmesa_context.h"
#include "visibility/registry.h"

namespace cgw::gl {
namespace {

constexpr int kDefaultThreads = 2;
constexpr double kDepthMax = 16777215.0;  // 2^24 - 1

using ClipControlFn = void (*)(GLenum, GLenum);
constexpr GLenum kUpperLeft = 0x8CA2;         // GL_UPPER_LEFT
constexpr GLenum kNegativeOneToOne = 0x935E;  // GL_NEGATIVE_ONE_TO_ONE

std::string renderer() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name != nullptr ? name : "unknown renderer";
}

class GlPeer final : public VisibilityAlgorithm {
 public:
  // Creates the context and draws once, so that llvmpipe's JIT compiles its shaders before the
  // timed runs: the bench times drawing, not start-up.
  void prepare(const ScreenScene& scene) const override { run(scene, nullptr); }

  VisibilityFrame run(const ScreenScene& scene,
                      Trace* /*trace: GL's steps are not visible*/) const override {
    const int w = scene.width(), h = scene.height();
    if (!context_ || context_->width() != w || context_->height() != h) {
      context_ = std::make_unique<OsMesaContext>(w, h);
    }
    context_->make_current();
    // Window origin at the top left, as ours, so GL's fill convention is applied in the same
    // orientation (glClipControl, GL 4.5 / ARB_clip_control).
    static const auto clip_control =
        reinterpret_cast<ClipControlFn>(OSMesaGetProcAddress("glClipControl"));
    if (clip_control == nullptr) {
      throw std::runtime_error("gl: this OpenGL (" + renderer() + ") lacks glClipControl (GL 4.5)");
    }
    clip_control(kUpperLeft, kNegativeOneToOne);

    glViewport(0, 0, w, h);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);  // every fragment, whatever its depth test says
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(glm::value_ptr(scene.view.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    std::uint64_t triangles = 0;
    glBegin(GL_TRIANGLES);
    for (const ScreenPolygon& poly : scene.polygons) {
      const PolygonId id = poly.id;
      glColor4ub(static_cast<GLubyte>(id & 0xFF), static_cast<GLubyte>((id >> 8) & 0xFF),
                 static_cast<GLubyte>((id >> 16) & 0xFF), static_cast<GLubyte>((id >> 24) & 0xFF));
      for (const Triangle& t : triangulate_polygon(poly.eye_vertices)) {
        for (std::size_t k : t) {
          const glm::dvec3& v = poly.eye_vertices[k];
          glVertex3d(v.x, v.y, v.z);
        }
        ++triangles;
      }
    }
    glEnd();
    glFinish();

    VisibilityFrame frame(w, h);
    std::vector<GLuint> depth(frame.pixel_count());
    std::vector<GLubyte> stencil(frame.pixel_count());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth.data());
    glReadPixels(0, 0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil.data());
    const std::vector<std::uint8_t>& rgba = context_->rgba();
    std::uint64_t fragments = 0;
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        // With the upper-left origin, row j of the buffers is our row j.
        const std::size_t src = std::size_t(j) * std::size_t(w) + std::size_t(i);
        const std::uint8_t* p = &rgba[src * 4];
        const std::size_t at = frame.index(i, j);
        frame.ids[at] =
            PolygonId{p[0]} | PolygonId{p[1]} << 8 | PolygonId{p[2]} << 16 | PolygonId{p[3]} << 24;
        frame.depth_complexity[at] = stencil[src];
        fragments += stencil[src];
        if (frame.ids[at] != kBackgroundId) {
          frame.depth[at] = static_cast<float>((depth[src] >> 8) / kDepthMax);
        }
      }
    }
    frame.counters.set("visibility/triangles_submitted", static_cast<double>(triangles));
    frame.counters.set("visibility/fragments", static_cast<double>(fragments));
    return frame;
  }

 private:
  mutable std::unique_ptr<OsMesaContext> context_;  // reused across repeats of one run
};

}  // namespace

VisibilityAlgorithmInfo gl_peer_info() {
  VisibilityAlgorithmInfo info;
  info.name = "gl";
  info.summary =
      "OpenGL through OSMesa (llvmpipe): flat colour = id, 24-bit depth test; the "
      "independent peer";
  info.exact = false;
  info.independent_peer = true;
  info.create = [](const OptionValues&) { return std::make_unique<GlPeer>(); };
  return info;
}

void register_gl_peer() {
  VisibilityRegistry& registry = VisibilityRegistry::instance();
  if (registry.find("gl") != nullptr) return;
  set_llvmpipe_threads(kDefaultThreads);
  registry.add(gl_peer_info());
}

}  // namespace cgw::gl
