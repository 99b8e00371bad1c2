#include <fstream>
#include <iostream>

#include "accel/region_pvs.h"
#include "commands/commands.h"
#include "io/file_guard.h"
#include "scene/scene_loader.h"

namespace cgw::cli {

FlagSpec scene_flag() { return {"scene", "FILE", "scene file (JSON, see docs/scene-format.md)"}; }
FlagSpec max_texels_flag() {
  return {"max-texels", "N",
          "texel budget of a scene's textures together, level 0 (default " +
              std::to_string(SceneLimits{}.max_texels) + " = 4096x4096, 256 MiB as RGBA floats)"};
}
FlagSpec size_flag() { return {"size", "WxH", "image size, overriding the scene's"}; }
FlagSpec repeat_flag(int default_repeat) {
  return {"repeat", "N",
          "run each algorithm N times; times are median, min, max (default " +
              std::to_string(default_repeat) + ")"};
}

SceneLimits scene_limits(const Args& args) {
  SceneLimits limits;
  if (auto v = args.get("max-texels")) {
    limits.max_texels =
        static_cast<std::uint64_t>(parse_count(*v, "--max-texels", 1, std::int64_t{1} << 34));
  }
  return limits;
}

Scene load_cli_scene_file(const Args& args, const std::filesystem::path& file) {
  return load_scene(file, scene_limits(args));
}

Scene load_cli_scene(const Args& args) {
  const SceneLimits limits = scene_limits(args);
  Scene scene = load_scene(args.require("scene"), limits);
  if (auto size = args.get("size")) {
    const auto [w, h] = parse_size(*size);
    scene.image.width = w;
    scene.image.height = h;
  }
  args.check_outputs();
  for (const std::string& w : scene.warnings) std::cerr << "warning: " << w << "\n";
  // A scene divided into cells gets its cells' visible sets ahead of any frame (cull=region-pvs).
  precompute_region_pvs(scene);
  return scene;
}

void write_json_file(const std::filesystem::path& path, const nlohmann::ordered_json& doc) {
  std::ofstream out = open_output_file(path);
  out << doc.dump(2) << "\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

}  // namespace cgw::cli
