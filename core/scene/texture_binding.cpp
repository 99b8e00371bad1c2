// The keys that bind a texture to polygons — "texture", "filter", "combine" — read the same way
// for a lone polygon and for a mesh (whose faces all share them).
#include <optional>

#include "scene/message_text.h"
#include "scene/scene_sections.h"

namespace cgw::scene_io {

TextureBinding read_texture_binding(const JsonReader& reader, const Json& object,
                                    const std::string& path) {
  TextureBinding b;
  b.origin = path;
  // Texture names resolve once every section is read; filter names are checked by the texture
  // family, which the scene does not know.
  const Json* texture = find_member(object, kTextureKey);
  if (texture) b.texture_name = reader.string(*texture, key_path(path, kTextureKey));
  if (texture && b.texture_name.empty()) {
    reader.fail(key_path(path, kTextureKey),
                "expected the name of an entry of \"textures\", got \"\"");
  }
  if (const Json* filter = find_member(object, kFilterKey)) {
    b.filter = reader.string(*filter, key_path(path, kFilterKey));
  }
  if (const Json* combine = find_member(object, kCombineKey)) {
    const std::string text = reader.string(*combine, key_path(path, kCombineKey));
    const std::optional<TextureCombine> parsed = combine_from_string(text);
    if (!parsed) {
      reader.fail(key_path(path, kCombineKey), "unknown combine function " + quoted_text(text) +
                                                   "; valid: replace, decal, modulate");
    }
    b.combine = *parsed;
  }
  if (!texture && (find_member(object, kFilterKey) || find_member(object, kCombineKey))) {
    reader.fail(path, "\"filter\" and \"combine\" need a \"texture\"");
  }
  return b;
}

void apply_texture_binding(const TextureBinding& binding, Polygon& polygon) {
  polygon.texture_name = binding.texture_name;
  polygon.texture_origin = binding.origin;
  polygon.texture_filter = binding.filter;
  polygon.texture_combine = binding.combine;
}

}  // namespace cgw::scene_io
