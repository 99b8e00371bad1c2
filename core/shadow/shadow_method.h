// The shadow family: the S_i of the illumination equation (illumination/shadow_factor.h), one
// algorithm per registry entry, each prepared once per frame for the scene and its lights and
// then asked at whatever points the shading method evaluates light (pixels for phong and exact,
// vertices for gouraud, centroids for flat):
//   none             every light reaches every point it faces
//   shadow-zbuffer   Williams 1978: the scene drawn from each light by any visibility algorithm
//                    into a depth map (six for a point light: a cube); a point is lit when it is
//                    not farther from the light than the map's depth there, less a bias
//   shadow-polygons  Atherton, Weiler and Greenberg 1978, the notes' shadow detail polygons: in
//                    object space, each polygon's shadowed parts (the others' outlines cast onto
//                    its plane from the light), so a point is in shadow when it lies in one
//   shadow-rays      the reference: a ray from the point to each light through the world-space
//                    caster (accel/world_rays.h)
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/options.h"
#include "family/registry.h"
#include "illumination/illumination_model.h"
#include "pipeline/screen_scene.h"

namespace cgw {

class WorldRayCaster;

// What preparing cost: published as shadow/... counters beside the queries' ShadowCounts.
struct ShadowBuild {
  double build_ms = 0.0;
  std::uint64_t maps = 0;            // shadow-zbuffer: depth maps drawn (cube faces count one each)
  std::uint64_t texels_written = 0;  // shadow-zbuffer: map texels that got a depth
  std::uint64_t detail_polygons = 0;  // shadow-polygons: shadow polygons cast onto receivers
  std::uint64_t pairs_tested = 0;     // shadow-polygons: occluder/receiver pairs looked at
  std::uint64_t lit_pieces = 0;       // shadow-polygons: lit detail pieces receivers are cut into
  std::uint64_t shadowed_pieces = 0;  // shadow-polygons: pieces in a shadow
  std::uint64_t triangles = 0;        // shadow-rays: triangles in the caster
};

// One depth map as the views show it: eye depth along the map's axis, infinity where empty.
struct ShadowMapView {
  std::string label;  // "+x", "directional"
  int width = 0, height = 0;
  std::vector<float> depth;
};

// A prepared shadow stage; also what the views draw (the light's depth maps).
class PreparedShadows : public ShadowFactor {
 public:
  ShadowBuild build;
  // The depth maps of light `light` (shadow-zbuffer; empty for the others).
  virtual std::vector<ShadowMapView> depth_maps(std::size_t /*light*/) const { return {}; }
};

class ShadowMethod {
 public:
  virtual ~ShadowMethod() = default;
  // Null: no shadows (none). `screen` is the frame's view (a peer that draws a screen-space
  // shadow mask needs it). Throws AlgorithmError when a limit cannot be met.
  virtual std::unique_ptr<PreparedShadows> prepare(const Scene& scene, const ScreenScene& screen,
                                                   const Lighting& lighting) const = 0;
};

struct ShadowInfo {
  std::string name;
  std::string summary;
  bool is_reference = false;
  std::vector<OptionSpec> options = {};
  std::function<std::unique_ptr<ShadowMethod>(const OptionValues&)> create = {};
};

using ShadowRegistry = Registry<ShadowInfo>;

ShadowInfo none_shadow_info();
ShadowInfo shadow_zbuffer_info();
ShadowInfo shadow_polygons_info();
ShadowInfo shadow_rays_info();
// Peers outside core (OpenGL's shadow map) register with ShadowRegistry::instance().add().

// Prepares the recipe's shadow choice (checked against the registry); null for none.
std::unique_ptr<PreparedShadows> prepare_shadows(const Scene& scene, const ScreenScene& screen,
                                                 const Lighting& lighting, const std::string& name,
                                                 const OptionValues& options);

// shadow-rays through a caster the caller has built already (the ray tracer's), so that one tree
// serves every ray of a frame; `offset` as shadow-rays' option. `filtered`: a transparent surface
// between the point and the light passes the mean of its Kt instead of hiding the light (the
// straight line to the light, not refracted: POV-Ray's rule for transparent objects' shadows).
std::unique_ptr<PreparedShadows> shadow_rays_through(std::shared_ptr<const WorldRayCaster> caster,
                                                     const Scene& scene, const Lighting& lighting,
                                                     double offset, bool filtered);

// A point's offset to the light: the unit vector towards it and the distance along it (infinity
// for a directional light), the same for every method.
struct TowardLight {
  glm::dvec3 direction{0.0};
  double distance = 0.0;
};
TowardLight toward_light(const Light& light, const glm::dvec3& point);

}  // namespace cgw
