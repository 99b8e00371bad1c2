// The "image" and "camera" sections: what is seen, and from where.
#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "scene/message_text.h"
#include "scene/scene_sections.h"

namespace cgw::scene_io {

namespace {
constexpr std::string_view kWidth = "width";
constexpr std::string_view kHeight = "height";
constexpr std::string_view kBackground = "background";
constexpr std::array<std::string_view, 3> kImageKeys = {kWidth, kHeight, kBackground};

constexpr std::string_view kProjection = "projection";
constexpr std::string_view kEye = "eye";
constexpr std::string_view kTarget = "target";
constexpr std::string_view kUp = "up";
constexpr std::string_view kFovy = "fovy";
constexpr std::string_view kNear = "near";
constexpr std::string_view kFar = "far";
constexpr std::array<std::string_view, 8> kCameraKeys = {kProjection, kEye,    kTarget, kUp,
                                                         kFovy,       kHeight, kNear,   kFar};

constexpr double kMaxFovyDeg = 180.0;
// Eye and target closer than this, relative to their distance from the origin, give no usable
// view direction.
constexpr double kSamePointRelative = 1e-12;
// Sine of the smallest angle allowed between up and the view direction; below it the camera's
// sideways axis (view x up) is numerically meaningless.
constexpr double kMinUpSine = 1e-9;

int read_image_side(const JsonReader& reader, const Json& value, std::string_view path,
                    const SceneLimits& limits) {
  const std::int64_t side = reader.integer(value, path);
  if (side < 1 || side > limits.max_image_side) {
    reader.fail(path, "expected an integer from 1 to max_image_side = " +
                          std::to_string(limits.max_image_side) + ", got " + std::to_string(side));
  }
  return static_cast<int>(side);
}

double read_positive(const JsonReader& reader, const Json& value, std::string_view path) {
  const double result = reader.number(value, path);
  if (result <= 0.0) reader.fail(path, "must be greater than 0, got " + format_number(result));
  return result;
}

void check_view(const JsonReader& reader, const Camera& camera) {
  const glm::dvec3 view = camera.target - camera.eye;
  const double scale = std::max({1.0, glm::length(camera.eye), glm::length(camera.target)});
  if (glm::length(view) <= kSamePointRelative * scale) {
    reader.fail("camera", "eye and target are the same point; the view direction is undefined");
  }
  const double up_length = glm::length(camera.up);
  if (up_length == 0.0) reader.fail("camera.up", "up must not be the zero vector");
  const double sine = glm::length(glm::cross(view / glm::length(view), camera.up / up_length));
  if (sine <= kMinUpSine) {
    reader.fail("camera.up",
                "up is parallel to the view direction (target - eye), so it does not "
                "say which way is up");
  }
  if (camera.near >= camera.far) {
    reader.fail("camera.far", "far (" + format_number(camera.far) +
                                  ") must be greater than near (" + format_number(camera.near) +
                                  ")");
  }
}
}  // namespace

ImageSpec read_image(const JsonReader& reader, const Json& value, const SceneLimits& limits) {
  const std::string path = "image";
  reader.expect_object(value, path, kImageKeys);
  ImageSpec image;
  if (const Json* w = find_member(value, kWidth)) {
    image.width = read_image_side(reader, *w, key_path(path, kWidth), limits);
  }
  if (const Json* h = find_member(value, kHeight)) {
    image.height = read_image_side(reader, *h, key_path(path, kHeight), limits);
  }
  if (const Json* b = find_member(value, kBackground)) {
    image.background = reader.color(*b, key_path(path, kBackground));
  }
  return image;
}

Camera read_camera(const JsonReader& reader, const Json& value) {
  const std::string path = "camera";
  reader.expect_object(value, path, kCameraKeys);
  Camera camera;
  if (const Json* p = find_member(value, kProjection)) {
    const std::string where = key_path(path, kProjection);
    const std::string name = reader.string(*p, where);
    const auto projection = projection_from_string(name);
    if (!projection) {
      reader.fail(where, "unknown projection " + quoted_text(name) + "; expected " +
                             quoted_text(to_string(Projection::perspective)) + " or " +
                             quoted_text(to_string(Projection::orthographic)));
    }
    camera.projection = *projection;
  }
  if (const Json* e = find_member(value, kEye)) camera.eye = reader.point(*e, key_path(path, kEye));
  if (const Json* t = find_member(value, kTarget)) {
    camera.target = reader.point(*t, key_path(path, kTarget));
  }
  if (const Json* u = find_member(value, kUp)) camera.up = reader.point(*u, key_path(path, kUp));
  if (const Json* f = find_member(value, kFovy)) {
    const std::string where = key_path(path, kFovy);
    camera.fovy_deg = reader.number(*f, where);
    if (camera.fovy_deg <= 0.0 || camera.fovy_deg >= kMaxFovyDeg) {
      reader.fail(where, "the field of view must lie strictly between 0 and 180 degrees, got " +
                             format_number(camera.fovy_deg));
    }
  }
  if (const Json* h = find_member(value, kHeight)) {
    camera.ortho_height = read_positive(reader, *h, key_path(path, kHeight));
  }
  if (const Json* n = find_member(value, kNear)) {
    camera.near = read_positive(reader, *n, key_path(path, kNear));
  }
  if (const Json* f = find_member(value, kFar)) {
    camera.far = read_positive(reader, *f, key_path(path, kFar));
  }
  check_view(reader, camera);
  return camera;
}

}  // namespace cgw::scene_io
