// Loading and validating scene files. Every rejection names the file and the place in it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace cgw {

// Explicit limits, checked in one place (the loader) and reported by name when exceeded.
struct SceneLimits {
  int max_image_side = 8192;             // pixels, width and height each
  std::size_t max_polygons = 2'000'000;  // after meshes are expanded
  std::size_t max_vertices_per_polygon = 4096;
  std::uintmax_t max_file_bytes = 256u << 20;  // scene and OBJ files
  double max_abs_coordinate = 1e12;            // world units
  // A polygon is planar when every vertex lies within this distance of its best-fit plane,
  // relative to the polygon's largest extent.
  double planarity_tolerance = 1e-6;
  int max_texture_side = 16384;  // texels, width and height each, files and procedural
  std::size_t max_textures = 256;
  // Level-0 texels of all the scene's textures together (files and procedural), checked when the
  // scene loads, before a texel is allocated: 2^24 is one 4096x4096 texture, 256 MiB as RGBA
  // floats (341 MiB with its mipmap). Commands take --max-texels N to raise it.
  std::uint64_t max_texels = std::uint64_t{1} << 24;
};

// A bad scene. what() is "FILE: LOCATION: MESSAGE" (LOCATION is "line L, column C" for
// syntax errors and a JSON path such as "polygons[3].vertices[1]" otherwise).
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, std::string location, std::string message);
  const std::string& file() const { return file_; }
  const std::string& location() const { return location_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, location_, message_;
};

Scene load_scene(const std::filesystem::path& path, const SceneLimits& limits = {});

// Parses scene JSON held in memory. `source` names it in errors; relative paths (OBJ files)
// resolve against `base_dir`.
Scene parse_scene(std::string_view json_text, const std::string& source,
                  const std::filesystem::path& base_dir, const SceneLimits& limits = {});

}  // namespace cgw
