#include "scene/json_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/key_suggestion.h"
#include "scene/message_text.h"
#include "scene/scene_loader.h"

namespace cgw::scene_io {

namespace {
// Beyond 2^53 a double no longer holds every integer, so a larger literal cannot be an exact
// integer once stored.
constexpr double kMaxExactInteger = 9007199254740992.0;

std::string valid_key_list(std::span<const std::string_view> valid) {
  std::string list;
  for (const std::string_view key : valid) {
    if (!list.empty()) list += ", ";
    list += quoted_text(key);
  }
  return list;
}
}  // namespace

std::string describe(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return value.size() == 1 ? "an array of 1 element"
                               : "an array of " + std::to_string(value.size()) + " elements";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "the number " + format_number(value.get<double>());
    case Json::value_t::binary:
    case Json::value_t::discarded:
      break;
  }
  return "an unsupported value";
}

const Json* find_member(const Json& object, std::string_view key) {
  const auto it = object.find(std::string(key));
  return it == object.end() ? nullptr : &*it;
}

void JsonReader::fail(std::string_view location, std::string message) const {
  throw SceneError(source_, std::string(location), std::move(message));
}

void JsonReader::expect_object(const Json& value, std::string_view path,
                               std::span<const std::string_view> valid) const {
  if (!value.is_object()) fail(path, "expected an object, got " + describe(value));
  for (const auto& member : value.items()) {
    const std::string& key = member.key();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    const auto suggestion = closest_word(key, valid);
    fail(key_path(path, key), "unknown key " + quoted_text(key) +
                                  (suggestion ? "; did you mean " + quoted_text(*suggestion) + "?"
                                              : "; valid keys here are " + valid_key_list(valid)));
  }
}

void JsonReader::expect_array(const Json& value, std::string_view path,
                              std::string_view what) const {
  if (!value.is_array()) {
    fail(path, "expected an array of " + std::string(what) + ", got " + describe(value));
  }
}

double JsonReader::number(const Json& value, std::string_view path) const {
  if (!value.is_number()) fail(path, "expected a number, got " + describe(value));
  const double result = value.get<double>();
  // The parser already rejects overflowing literals; this guards documents built in memory.
  if (!std::isfinite(result)) fail(path, "expected a finite number");
  return result;
}

double JsonReader::coordinate(const Json& value, std::string_view path) const {
  const double result = number(value, path);
  if (std::abs(result) > max_abs_coordinate_) {
    fail(path, format_number(result) +
                   " is beyond max_abs_coordinate = " + format_number(max_abs_coordinate_));
  }
  return result;
}

std::int64_t JsonReader::integer(const Json& value, std::string_view path) const {
  if (value.is_number_integer()) {
    if (value.is_number_unsigned() &&
        value.get<std::uint64_t>() >
            static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail(path, "integer " + value.dump() + " is too large");
    }
    return value.get<std::int64_t>();
  }
  // Accept integral floats such as 1e3 or 640.0: the value, not the spelling, matters.
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (std::isfinite(d) && std::floor(d) == d && std::abs(d) <= kMaxExactInteger) {
      return static_cast<std::int64_t>(d);
    }
  }
  fail(path, "expected an integer, got " + describe(value));
}

std::string JsonReader::string(const Json& value, std::string_view path) const {
  if (!value.is_string()) fail(path, "expected a string, got " + describe(value));
  return value.get<std::string>();
}

void JsonReader::expect_numbers(const Json& value, std::string_view path, std::size_t count,
                                std::string_view shape) const {
  if (!value.is_array() || value.size() != count) {
    fail(path, "expected an array of " + std::to_string(count) + " numbers " + std::string(shape) +
                   ", got " + describe(value));
  }
}

glm::dvec3 JsonReader::point(const Json& value, std::string_view path) const {
  expect_numbers(value, path, 3, "[x, y, z]");
  return {coordinate(value[0], index_path(path, 0)), coordinate(value[1], index_path(path, 1)),
          coordinate(value[2], index_path(path, 2))};
}

glm::dvec3 JsonReader::numbers3(const Json& value, std::string_view path) const {
  expect_numbers(value, path, 3, "[x, y, z]");
  return {number(value[0], index_path(path, 0)), number(value[1], index_path(path, 1)),
          number(value[2], index_path(path, 2))};
}

glm::dvec2 JsonReader::uv(const Json& value, std::string_view path) const {
  expect_numbers(value, path, 2, "[u, v]");
  return {coordinate(value[0], index_path(path, 0)), coordinate(value[1], index_path(path, 1))};
}

glm::vec3 JsonReader::color(const Json& value, std::string_view path) const {
  expect_numbers(value, path, 3, "[r, g, b]");
  glm::vec3 result;
  for (glm::length_t i = 0; i < 3; ++i) {
    const std::string component_path = index_path(path, static_cast<std::size_t>(i));
    const double c = number(value[static_cast<std::size_t>(i)], component_path);
    if (c < 0.0 || c > 1.0) {
      fail(component_path, "colour component " + format_number(c) + " is outside [0, 1]");
    }
    result[i] = static_cast<float>(c);
  }
  return result;
}

}  // namespace cgw::scene_io
