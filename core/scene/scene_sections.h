// Readers for the top-level sections of a scene file, called by parse_scene in file order.
#pragma once

#include <filesystem>

#include "scene/json_reader.h"
#include "scene/polygon_collector.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace cgw::scene_io {

ImageSpec read_image(const JsonReader& reader, const Json& value, const SceneLimits& limits);
Camera read_camera(const JsonReader& reader, const Json& value);
void read_polygons(const JsonReader& reader, const Json& value, PolygonCollector& collector);
// OBJ paths resolve against `base_dir`.
void read_meshes(const JsonReader& reader, const Json& value, const std::filesystem::path& base_dir,
                 const SceneLimits& limits, PolygonCollector& collector);

// "cells" and "portals" (from-region visibility). Portals name their cells, so they are read
// once all cells are known.
std::vector<Cell> read_cells(const JsonReader& reader, const Json& value);
std::vector<Portal> read_portals(const JsonReader& reader, const Json& value,
                                 const std::vector<Cell>& cells);
// Image files resolve against `base_dir`; the texels themselves are read by core/texture.
std::vector<TextureDesc> read_textures(const JsonReader& reader, const Json& value,
                                       const std::filesystem::path& base_dir,
                                       const SceneLimits& limits);
// Gives each textured polygon the index of its texture; unknown names fail at the polygon.
void resolve_texture_names(const JsonReader& reader, Scene& scene);

}  // namespace cgw::scene_io
