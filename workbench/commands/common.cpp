#include <fstream>
#include <iostream>

#include "accel/region_pvs.h"
#include "commands/commands.h"
#include "scene/scene_loader.h"

namespace cgw::cli {

FlagSpec scene_flag() { return {"scene", "FILE", "scene file (JSON, see docs/scene-format.md)"}; }
FlagSpec size_flag() { return {"size", "WxH", "image size, overriding the scene's"}; }
FlagSpec repeat_flag(int default_repeat) {
  return {"repeat", "N",
          "run each algorithm N times; times are median, min, max (default " +
              std::to_string(default_repeat) + ")"};
}

Scene load_cli_scene(const Args& args) {
  const SceneLimits limits;
  Scene scene = load_scene(args.require("scene"), limits);
  if (auto size = args.get("size")) {
    const auto [w, h] = parse_size(*size);
    if (w < 1 || h < 1 || w > limits.max_image_side || h > limits.max_image_side) {
      throw UsageError("--size " + *size + ": each side must be in [1, " +
                       std::to_string(limits.max_image_side) + "]");
    }
    scene.image.width = w;
    scene.image.height = h;
  }
  for (const std::string& w : scene.warnings) std::cerr << "warning: " << w << "\n";
  // A scene divided into cells gets its cells' visible sets ahead of any frame (cull=region-pvs).
  precompute_region_pvs(scene);
  return scene;
}

void write_json_file(const std::filesystem::path& path, const nlohmann::ordered_json& doc) {
  std::ofstream out(path);
  out << doc.dump(2) << "\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

}  // namespace cgw::cli
