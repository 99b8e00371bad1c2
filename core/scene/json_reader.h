// Typed reads from the parsed scene document. Every read takes the value's JSON path, and every
// failure throws SceneError naming that path and saying what was expected and what was found.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "scene/json_document.h"

namespace cgw::scene_io {

// "a string", "an array of 2 elements", "a number", ...: what a value is, for messages.
std::string describe(const Json& value);

// The member `key` of an object, or nullptr when it is absent.
const Json* find_member(const Json& object, std::string_view key);

class JsonReader {
 public:
  JsonReader(std::string source, double max_abs_coordinate)
      : source_(std::move(source)), max_abs_coordinate_(max_abs_coordinate) {}

  const std::string& source() const { return source_; }
  double max_abs_coordinate() const { return max_abs_coordinate_; }

  [[noreturn]] void fail(std::string_view location, std::string message) const;

  // `value` must be an object whose keys are all in `valid`. An unknown key is reported at its
  // own path with the closest valid key, or with the list of valid keys when none is close.
  void expect_object(const Json& value, std::string_view path,
                     std::span<const std::string_view> valid) const;
  // `value` must be an array; `what` names its elements in the message ("vertices").
  void expect_array(const Json& value, std::string_view path, std::string_view what) const;

  double number(const Json& value, std::string_view path) const;      // finite
  double coordinate(const Json& value, std::string_view path) const;  // |c| <= max_abs_coordinate
  std::int64_t integer(const Json& value, std::string_view path) const;
  std::string string(const Json& value, std::string_view path) const;

  glm::dvec3 point(const Json& value, std::string_view path) const;     // [x, y, z], coordinates
  glm::dvec3 numbers3(const Json& value, std::string_view path) const;  // [a, b, c], any finite
  glm::dvec2 uv(const Json& value, std::string_view path) const;        // [u, v], coordinates
  glm::vec3 color(const Json& value, std::string_view path) const;      // [r, g, b] in [0, 1]

 private:
  void expect_numbers(const Json& value, std::string_view path, std::size_t count,
                      std::string_view shape) const;

  std::string source_;
  double max_abs_coordinate_;
};

}  // namespace cgw::scene_io
