// The shading sections of a scene file: "materials", "lights" and "ambient" (the notes'
// illumination equation I = Ia Ka + sum_i f(d_i) Ip_i [Kd (L.N) + Ks (R.V)^n]), and the
// polygons' "material" names resolved against them.
#include <array>
#include <cmath>
#include <string_view>

#include "common/options.h"
#include "scene/message_text.h"
#include "scene/scene_sections.h"

namespace cgw::scene_io {

namespace {
constexpr std::string_view kName = "name";
constexpr std::string_view kAmbient = "ambient";
constexpr std::string_view kDiffuse = "diffuse";
constexpr std::string_view kSpecular = "specular";
constexpr std::string_view kExponent = "exponent";
constexpr std::string_view kEmission = "emission";
constexpr std::string_view kTransmission = "transmission";
constexpr std::string_view kReflection = "reflection";
constexpr std::string_view kIor = "ior";
constexpr std::array<std::string_view, 9> kMaterialKeys = {
    kName, kAmbient, kDiffuse, kSpecular, kExponent, kEmission, kTransmission, kReflection, kIor};

constexpr std::string_view kType = "type";
constexpr std::string_view kPosition = "position";
constexpr std::string_view kDirection = "direction";
constexpr std::string_view kIntensity = "intensity";
constexpr std::string_view kAttenuation = "attenuation";
constexpr std::string_view kCutoff = "cutoff";
constexpr std::array<std::string_view, 7> kLightKeys = {
    kType, kPosition, kDirection, kIntensity, kAttenuation, kCutoff, kExponent};

constexpr double kMaxExponent = 1e6;   // (R.V)^n is 0 to double precision long before this
constexpr double kMaxIntensity = 1e6;  // per channel
constexpr double kMaxIor = 10.0;

glm::dvec3 non_negative3(const JsonReader& reader, const Json& v, const std::string& path,
                         double max) {
  const glm::dvec3 x = reader.numbers3(v, path);
  for (int c = 0; c < 3; ++c) {
    if (x[c] < 0 || x[c] > max) {
      reader.fail(path, "each value must lie in [0, " + format_number(max) + "], got " +
                            format_number(x[c]));
    }
  }
  return x;
}

double number_in(const JsonReader& reader, const Json& v, const std::string& path, double lo,
                 double hi) {
  const double x = reader.number(v, path);
  if (x < lo || x > hi) {
    reader.fail(path, "must lie in [" + format_number(lo) + ", " + format_number(hi) + "], got " +
                          format_number(x));
  }
  return x;
}

glm::dvec3 unit_direction(const JsonReader& reader, const Json& v, const std::string& path) {
  const glm::dvec3 d = reader.numbers3(v, path);
  const double length = glm::length(d);
  if (!(length > 0) || !std::isfinite(length))
    reader.fail(path, "a direction must have a non-zero length");
  return d / length;
}

glm::dvec3 color3(const JsonReader& reader, const Json& object, std::string_view key,
                  const std::string& path, glm::dvec3 fallback) {
  const Json* v = find_member(object, key);
  return v ? glm::dvec3(reader.color(*v, key_path(path, key))) : fallback;
}
}  // namespace

std::vector<Material> read_materials(const JsonReader& reader, const Json& value) {
  const std::string section = "materials";
  reader.expect_array(value, section, "material objects");
  std::vector<Material> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const Json& object = value[i];
    const std::string path = index_path(section, i);
    reader.expect_object(object, path, kMaterialKeys);
    Material m;
    m.origin = path;
    const Json* name = find_member(object, kName);
    if (!name) reader.fail(path, "missing required key \"name\" (polygons name their material)");
    m.name = reader.string(*name, key_path(path, kName));
    for (const Material& earlier : out) {
      if (earlier.name == m.name)
        reader.fail(key_path(path, kName),
                    "material " + quoted_text(m.name) + " is also defined at " + earlier.origin);
    }
    m.ka = color3(reader, object, kAmbient, path, m.ka);
    m.kd = color3(reader, object, kDiffuse, path, m.kd);
    m.ks = color3(reader, object, kSpecular, path, m.ks);
    m.emission = color3(reader, object, kEmission, path, m.emission);
    m.kt = color3(reader, object, kTransmission, path, m.kt);
    m.kr = color3(reader, object, kReflection, path, m.kr);
    if (const Json* n = find_member(object, kExponent))
      m.exponent = number_in(reader, *n, key_path(path, kExponent), 0, kMaxExponent);
    if (const Json* n = find_member(object, kIor))
      m.ior = number_in(reader, *n, key_path(path, kIor), 1.0 / kMaxIor, kMaxIor);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<Light> read_lights(const JsonReader& reader, const Json& value) {
  const std::string section = "lights";
  reader.expect_array(value, section, "light objects");
  std::vector<Light> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const Json& object = value[i];
    const std::string path = index_path(section, i);
    reader.expect_object(object, path, kLightKeys);
    Light light;
    light.origin = path;
    if (const Json* t = find_member(object, kType)) {
      const std::string type = reader.string(*t, key_path(path, kType));
      const auto kind = light_kind_from_string(type);
      if (!kind)
        reader.fail(key_path(path, kType), "unknown light type " + quoted_text(type) +
                                               "; valid: point, directional, spot");
      light.kind = *kind;
    }
    const bool positioned = light.kind != LightKind::directional;
    const bool aimed = light.kind != LightKind::point;
    const Json* position = find_member(object, kPosition);
    const Json* direction = find_member(object, kDirection);
    if (positioned && !position)
      reader.fail(path, "a " + std::string(to_string(light.kind)) + " light needs \"position\"");
    if (!positioned && position)
      reader.fail(key_path(path, kPosition),
                  "a directional light has no position; give \"direction\"");
    if (aimed && !direction)
      reader.fail(path, "a " + std::string(to_string(light.kind)) + " light needs \"direction\"");
    if (!aimed && direction)
      reader.fail(key_path(path, kDirection),
                  "a point light shines every way; use type \"spot\" to aim it");
    if (position) light.position = reader.point(*position, key_path(path, kPosition));
    if (direction) light.direction = unit_direction(reader, *direction, key_path(path, kDirection));
    if (const Json* v = find_member(object, kIntensity))
      light.intensity = non_negative3(reader, *v, key_path(path, kIntensity), kMaxIntensity);
    if (const Json* v = find_member(object, kAttenuation)) {
      if (!positioned)
        reader.fail(key_path(path, kAttenuation),
                    "a directional light is not attenuated (it has no distance)");
      const glm::dvec3 c = non_negative3(reader, *v, key_path(path, kAttenuation), kMaxIntensity);
      if (c.x + c.y + c.z <= 0)
        reader.fail(key_path(path, kAttenuation),
                    "[c0, c1, c2] must not all be 0: f(d) = min(1 / (c0 + c1 d + c2 d^2), 1)");
      light.c0 = c.x, light.c1 = c.y, light.c2 = c.z;
    }
    const Json* cutoff = find_member(object, kCutoff);
    const Json* exponent = find_member(object, kExponent);
    if (light.kind != LightKind::spot && (cutoff || exponent)) {
      reader.fail(key_path(path, cutoff ? kCutoff : kExponent), "only a spot light has a cone");
    }
    if (cutoff) light.spot_cutoff_deg = number_in(reader, *cutoff, key_path(path, kCutoff), 0, 90);
    if (exponent)
      light.spot_exponent =
          number_in(reader, *exponent, key_path(path, kExponent), 0, kMaxExponent);
    out.push_back(light);
  }
  return out;
}

glm::dvec3 read_ambient(const JsonReader& reader, const Json& value) {
  return non_negative3(reader, value, "ambient", kMaxIntensity);
}

void resolve_material_names(const JsonReader& reader, Scene& scene) {
  for (Polygon& p : scene.polygons) {
    if (p.material_name.empty()) continue;
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
      if (scene.materials[m].name == p.material_name) p.material = static_cast<int>(m);
    }
    if (p.material < 0) {
      std::vector<std::string> names;
      for (const Material& m : scene.materials) names.push_back(m.name);
      reader.fail(p.origin, "unknown material " + quoted_text(p.material_name) +
                                (names.empty() ? std::string("; the scene defines no \"materials\"")
                                               : "; defined: " + join(names, ", ")));
    }
  }
}

}  // namespace cgw::scene_io
