// Scene text to JSON document. Objects keep their keys in the order written (the file order
// decides polygon ids). Beyond what nlohmann's own parser checks, this rejects duplicate keys
// (nlohmann silently keeps the last) and absurd nesting (which only exhausts memory).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace cgw::scene_io {

using Json = nlohmann::ordered_json;

// Throws SceneError(source, "line L, column C", ...) for syntax errors and SceneError(source,
// PATH, ...) for duplicate keys, too deep nesting and numbers beyond the range of a double.
Json parse_json_document(std::string_view text, const std::string& source);

// "line L, column C" of the byte at `offset` (0-based) in `text`; lines and columns count from 1,
// columns in characters (UTF-8 code points), as editors show them.
std::string line_and_column(std::string_view text, std::size_t offset);

// JSON paths as errors print them: `camera.fovy`, `polygons[3].vertices[1]`.
std::string key_path(std::string_view parent, std::string_view key);
std::string index_path(std::string_view parent, std::size_t index);

}  // namespace cgw::scene_io
