#include "raytrace/ray_tracer.h"

#include <algorithm>

#include "accel/aabb.h"
#include "shading/surface_buffer.h"
#include "shadow/shadow_method.h"

namespace cgw {

namespace {
// Secondary rays start this far along, relative to the scene's largest coordinate: what the
// excluded polygon does not cover (a ray leaving through a vertex shared with a neighbour).
constexpr double kRelativeOffset = 1e-9;

double largest(const glm::dvec3& v) { return std::max({v.x, v.y, v.z}); }
bool any_positive(const glm::dvec3& v) { return largest(v) > 0.0; }
}  // namespace

RaytraceCounts& RaytraceCounts::operator+=(const RaytraceCounts& o) {
  primary += o.primary, reflected += o.reflected, refracted += o.refracted, shadow += o.shadow;
  missed += o.missed, by_weight += o.by_weight, by_depth += o.by_depth;
  total_internal_reflections += o.total_internal_reflections;
  media_overflows += o.media_overflows;
  triangle_tests += o.triangle_tests, nodes_visited += o.nodes_visited;
  for (std::size_t d = 0; d < rays_at_depth.size(); ++d) rays_at_depth[d] += o.rays_at_depth[d];
  samples += o.samples, aa_splits += o.aa_splits;
  illumination += o.illumination;
  return *this;
}

RayTracer::RayTracer(const Scene& scene, const WorldRayCaster& caster,
                     const IlluminationModel& model, const Lighting& lighting,
                     const RaytraceSettings& settings, TexelLookup texel)
    : scene_(scene),
      caster_(caster),
      model_(model),
      lighting_(lighting),
      settings_(settings),
      texel_(std::move(texel)) {
  plane_normal_.resize(scene.polygons.size() + 1);
  material_.resize(scene.polygons.size() + 1);
  solid_.resize(scene.polygons.size() + 1, 0);
  Aabb box;
  for (const Polygon& p : scene.polygons) {
    plane_normal_[p.id] = polygon_geometry(p, scene.camera).plane_normal;
    material_[p.id] =
        p.material >= 0 ? scene.materials[std::size_t(p.material)] : default_material(p.color);
    solid_[p.id] = material_[p.id].ior != 1.0 || p.surface >= 0 || p.object != 0;
    for (const glm::dvec3& v : p.vertices) box.extend(v);
  }
  const glm::dvec3 m = box.empty() ? glm::dvec3(1.0) : glm::max(glm::abs(box.lo), glm::abs(box.hi));
  t_min_ = kRelativeOffset * std::max(largest(m), 1e-300);
}

glm::dvec3 RayTracer::trace(const WorldRay& ray, const PixelSample& sample, RaytraceCounts& counts,
                            RayTree* tree) const {
  const glm::dvec3 c = cast(ray, Path{}, &sample, counts, tree);
  if (tree) tree->color = c;
  return c;
}

glm::dvec3 RayTracer::shade(const WorldRay& ray, const SurfaceHit& hit, RaytraceCounts& counts,
                            RayTree* tree) const {
  ++counts.primary;
  ++counts.rays_at_depth[0];
  int node = -1;
  if (tree) {
    RayNode n;
    n.origin = ray.origin;
    n.direction = glm::normalize(ray.direction);
    n.t = hit.t;
    n.polygon = hit.polygon;
    tree->nodes.push_back(n);
    node = int(tree->nodes.size() - 1);
  }
  const glm::dvec3 c = shade_hit(ray, hit, Path{}, counts, tree, node);
  if (tree) tree->color = c;
  return c;
}

glm::dvec3 RayTracer::cast(const WorldRay& ray, const Path& path, const PixelSample* sample,
                           RaytraceCounts& counts, RayTree* tree) const {
  switch (path.kind) {
    case RayKind::primary:
      ++counts.primary;
      break;
    case RayKind::reflected:
      ++counts.reflected;
      break;
    case RayKind::refracted:
      ++counts.refracted;
      break;
    case RayKind::shadow:
      break;
  }
  ++counts.rays_at_depth[std::size_t(path.depth)];
  if (log_) log_->push_back({ray, false});
  WorldRayCounts rc;
  const std::optional<WorldHit> hit = caster_.closest(ray, rc);
  counts.triangle_tests += rc.triangle_tests, counts.nodes_visited += rc.nodes_visited;
  int node = -1;
  if (tree) {
    RayNode n;
    n.parent = path.parent;
    n.kind = path.kind;
    n.depth = path.depth;
    n.weight = path.weight;
    n.throughput = path.throughput;
    n.origin = ray.origin;
    n.direction = glm::normalize(ray.direction);
    if (hit) n.t = hit->t, n.polygon = hit->polygon;
    tree->nodes.push_back(n);
    node = int(tree->nodes.size() - 1);
  }
  if (!hit) {
    ++counts.missed;
    const glm::dvec3 background(scene_.image.background);
    if (tree) {
      tree->nodes[std::size_t(node)].end = RayEnd::missed;
      tree->nodes[std::size_t(node)].color = background;
    }
    return background;
  }
  SurfaceHit s;
  s.point = hit->point;
  s.normal = hit->shading_normal;
  s.polygon = hit->polygon;
  s.t = hit->t;
  const Polygon& p = scene_.polygons[hit->polygon - 1];
  if (p.texture >= 0 && !p.uvs.empty() && texel_) s.texel = texel_(p, hit->uv, sample);
  return shade_hit(ray, s, path, counts, tree, node);
}

glm::dvec3 RayTracer::shade_hit(const WorldRay& ray, const SurfaceHit& hit, const Path& path,
                                RaytraceCounts& counts, RayTree* tree, int node) const {
  const glm::dvec3 d = glm::normalize(ray.direction);
  const Material& m = material_[hit.polygon];
  // Which side the ray comes from, by the polygon's winding; both normals turned to face it.
  const glm::dvec3 plane = plane_normal_[hit.polygon];
  const bool entering = glm::dot(d, plane) < 0.0;
  const glm::dvec3 facing = entering ? plane : -plane;
  glm::dvec3 normal = hit.normal;
  if (glm::dot(normal, facing) < 0.0) normal = -normal;

  // The local term.
  SurfacePointInput in;
  in.position = hit.point;
  in.normal = normal;
  in.to_eye = -d;
  in.reflectance = reflectance_of(m);
  if (hit.texel) in.reflectance.ka = in.reflectance.kd = *hit.texel;
  in.polygon = hit.polygon;
  if (log_) {
    for (const Light& light : lighting_.lights) {
      const TowardLight to = toward_light(light, hit.point);
      if (glm::dot(to.direction, normal) > 0.0)
        log_->push_back(
            {WorldRay{hit.point, to.direction, t_min_, to.distance, hit.polygon}, true});
    }
  }
  const std::uint64_t shadow_rays_before = counts.illumination.shadow.rays;
  const glm::dvec3 local = model_.evaluate(in, lighting_, counts.illumination).color;
  counts.shadow += counts.illumination.shadow.rays - shadow_rays_before;
  if (tree) {
    RayNode& n = tree->nodes[std::size_t(node)];
    n.local = local;
    n.entering = entering;
    record_shadow_rays(in, path.depth, path.throughput, *tree, node);
  }

  // How the surface divides what is not its local term between the two child rays.
  glm::dvec3 kr = m.kr, kt = m.kt;
  double n1 = path.media.top(), n2 = n1;
  const bool solid = any_positive(kt) && solid_[hit.polygon];
  if (solid) {
    n1 = entering ? path.media.top() : m.ior;
    n2 = entering ? m.ior : path.media.below_top();
  }
  std::optional<Refraction> refraction;
  if (any_positive(kt)) {
    refraction = n1 == n2 ? Refraction{d, glm::dot(normal, -d), glm::dot(normal, -d)}
                          : refract_direction(d, normal, n1 / n2);
  }
  const bool tir = any_positive(kt) && !refraction;
  if (tir) {
    ++counts.total_internal_reflections;
    kr += kt;
    kt = glm::dvec3(0.0);
  } else if (solid && settings_.fresnel != FresnelMode::none) {
    const double cos_i = glm::dot(normal, -d);
    const FresnelSplit f = settings_.fresnel == FresnelMode::exact ? fresnel_exact(cos_i, n1, n2)
                                                                   : fresnel_schlick(cos_i, n1, n2);
    kr += kt * f.reflected;
    kt *= f.transmitted;
  }
  if (tree) {
    RayNode& n = tree->nodes[std::size_t(node)];
    n.n1 = n1, n.n2 = n2, n.total_internal_reflection = tir;
  }

  glm::dvec3 color = local;
  if (any_positive(kr)) {
    glm::dvec3 r = reflect_direction(d, normal);
    // An interpolated normal can turn the mirror direction below the surface: the plane's then.
    if (glm::dot(r, facing) <= 0.0) r = reflect_direction(d, facing);
    color += child(RayKind::reflected, hit.point, r, hit.polygon, kr, path, path.media, counts,
                   tree, node);
  }
  if (any_positive(kt) && refraction) {
    glm::dvec3 t = refraction->direction;
    if (n1 != n2 && glm::dot(t, facing) >= 0.0) {
      // The interpolated normal would keep the ray on this side: refract about the plane.
      if (const auto by_plane = refract_direction(d, facing, n1 / n2)) t = by_plane->direction;
    }
    Media media = path.media;
    if (solid && entering) {
      if (media.size < kMaxNestedMedia) {
        media.ior[std::size_t(media.size++)] = m.ior;
      } else {
        ++counts.media_overflows;
      }
    } else if (solid && media.size > 0) {
      --media.size;
    }
    color +=
        child(RayKind::refracted, hit.point, t, hit.polygon, kt, path, media, counts, tree, node);
  }
  if (tree) tree->nodes[std::size_t(node)].color = color;
  return color;
}

glm::dvec3 RayTracer::child(RayKind kind, const glm::dvec3& origin, const glm::dvec3& direction,
                            PolygonId leaving, const glm::dvec3& coefficient, const Path& parent,
                            const Media& media, RaytraceCounts& counts, RayTree* tree,
                            int node) const {
  Path path;
  path.kind = kind;
  path.depth = parent.depth + 1;
  path.weight = parent.weight * largest(coefficient);
  path.throughput = parent.throughput * coefficient;
  path.media = media;
  path.parent = node;
  const bool too_deep = path.depth > settings_.max_depth;
  const bool too_light = !too_deep && path.weight < settings_.min_weight;
  if (too_deep || too_light) {
    ++(too_deep ? counts.by_depth : counts.by_weight);
    if (tree) {
      RayNode n;
      n.parent = node;
      n.kind = kind;
      n.end = too_deep ? RayEnd::by_depth : RayEnd::by_weight;
      n.depth = path.depth;
      n.weight = path.weight;
      n.throughput = path.throughput;
      n.origin = origin;
      n.direction = direction;
      tree->nodes.push_back(n);
    }
    return glm::dvec3(0.0);
  }
  const WorldRay ray{origin, direction, t_min_, std::numeric_limits<double>::infinity(), leaving};
  return coefficient * cast(ray, path, nullptr, counts, tree);
}

void RayTracer::record_shadow_rays(const SurfacePointInput& in, int depth,
                                   const glm::dvec3& throughput, RayTree& tree, int node) const {
  // For the inspector only: S_i asked again per light the point faces, uncounted.
  for (std::size_t l = 0; l < lighting_.lights.size(); ++l) {
    const TowardLight to = toward_light(lighting_.lights[l], in.position);
    if (glm::dot(to.direction, in.normal) <= 0.0) continue;
    RayNode n;
    n.parent = node;
    n.kind = RayKind::shadow;
    n.depth = depth;
    n.throughput = throughput;
    n.origin = in.position;
    n.direction = to.direction;
    n.t = std::isfinite(to.distance) ? to.distance : 0.0;
    n.light = int(l);
    ShadowCounts ignored;
    if (lighting_.shadow) {
      const ShadowAnswer a =
          lighting_.shadow->query(l, ShadowSample{in.position, in.normal, in.polygon}, ignored);
      n.visible = a.visible;
      n.polygon = a.occluder;
    }
    n.end = n.visible > 0.0 ? RayEnd::light_seen : RayEnd::light_hidden;
    tree.nodes.push_back(n);
  }
}

}  // namespace cgw
