// What each fuzz target does with one input, shared by the libFuzzer targets (fuzz/*_fuzzer.cpp)
// and the regression test that replays every saved input (tests/fuzz_regressions_test.cpp), so
// an input that once failed is checked in every build, sanitizers or not. The contract: bad input
// is a SceneError naming the file and the place; nothing else may escape, crash, hang or trip a
// sanitizer. Limits are small so that each input is quick.
#pragma once

#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "pipeline/screen_scene.h"
#include "scene/obj_import.h"
#include "scene/scene_loader.h"
#include "texture/texture_source.h"

namespace cgw::fuzz {

inline SceneLimits small_limits() {
  SceneLimits limits;
  limits.max_image_side = 64;
  limits.max_polygons = 20'000;
  limits.max_file_bytes = 1 << 20;
  limits.max_texels = 1 << 16;
  limits.max_texture_side = 512;
  return limits;
}

// The scene loader on the bytes, then the view pipeline and the textures of what loads.
// Relative OBJ paths resolve against `base_dir` (the shipped scenes, where the seeds come from).
inline void scene_input(const std::uint8_t* data, std::size_t size,
                        const std::filesystem::path& base_dir) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const SceneLimits limits = small_limits();
  try {
    const Scene scene = parse_scene(text, "fuzz.json", base_dir, limits);
    const ScreenScene screen = build_screen_scene(scene);
    (void)make_scene_textures(scene, limits);
    (void)screen.polygons.size();
  } catch (const SceneError&) {
  }
}

inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("cgw_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// The first byte chooses: even, the rest is an OBJ file; odd, an image file read as a texture,
// its format by the second byte (PNG, TGA, PPM, BMP, HDR, OpenEXR, TIFF, through OpenImageIO).
inline void obj_texture_input(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return;
  try {
    if (data[0] % 2 == 0) {
      const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
      (void)scene_io::parse_obj(text, "fuzz.json", "meshes[0].obj", "OBJ file \"fuzz.obj\"");
      return;
    }
    static constexpr std::array<const char*, 7> kExtensions = {".png", ".tga", ".ppm", ".bmp",
                                                               ".hdr", ".exr", ".tif"};
    const std::filesystem::path file =
        scratch_dir() / (std::string("texture") + kExtensions[data[1] % kExtensions.size()]);
    {
      std::ofstream out(file, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(data + 2), static_cast<std::streamsize>(size - 2));
    }
    TextureDesc desc;
    desc.name = "fuzz";
    desc.origin = "textures[0]";
    desc.file = file;
    (void)make_texture(desc, "fuzz.json", small_limits());
  } catch (const SceneError&) {
  }
}

}  // namespace cgw::fuzz
