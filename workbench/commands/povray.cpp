// workbench povray: our Whitted ray tracer and POV-Ray 3.7 on the same scene, the same limits,
// the same threads: both images, their difference, and both rates.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "color/srgb.h"
#include "commands/commands.h"
#include "commands/recipe_args.h"
#include "frame/render_frame.h"
#include "io/file_guard.h"
#include "io/image_io.h"
#include "measure/image_error.h"
#include "measure/visualize.h"
#include "peers/povray_peer.h"
#include "peers/povray_scene.h"
#include "report/color_bar_image.h"

namespace cgw::cli {
namespace {

constexpr double kDifferenceFullScale = 16.0 / 255.0;  // red at 16 8-bit steps

struct ImageDifference {
  double mean[3] = {0.0, 0.0, 0.0};  // 8-bit steps
  int max[3] = {0, 0, 0};
  std::size_t beyond_one_step = 0, beyond_eight_steps = 0;
};

int channel(const Rgb8& p, int c) { return c == 0 ? p.r : c == 1 ? p.g : p.b; }

ImageDifference difference(const Image8& a, const Image8& b) {
  ImageDifference d;
  for (std::size_t k = 0; k < a.pixels.size(); ++k) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) {
      const int e = std::abs(channel(a.pixels[k], c) - channel(b.pixels[k], c));
      d.mean[c] += e;
      d.max[c] = std::max(d.max[c], e);
      largest = std::max(largest, e);
    }
    d.beyond_one_step += largest > 1;
    d.beyond_eight_steps += largest > 8;
  }
  for (double& m : d.mean) m /= double(std::max<std::size_t>(a.pixels.size(), 1));
  return d;
}

std::vector<glm::vec3> decoded(const Image8& image) {
  std::vector<glm::vec3> out(image.pixels.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    for (int c = 0; c < 3; ++c)
      out[k][c] = srgb_to_linear(float(channel(image.pixels[k], c)) / 255.0f);
  }
  return out;
}

int run_povray_command(const Args& args) {
  const Scene scene = load_cli_scene(args);
  const std::filesystem::path dir = args.require("out");
  Recipe recipe = recipe_from_args(args);
  if (!args.has("raytrace")) recipe.set(Stage::raytrace, "whitted");
  if (recipe.raytrace.name == "none")
    throw UsageError("povray compares ray tracers: give --raytrace whitted[:options]");
  const int threads = args.get_int("threads", 2, 1, 64);
  recipe.raytrace.options["threads"] = std::to_string(threads);
  const RaytraceSettings settings =
      raytrace_settings(recipe.raytrace.name, recipe.raytrace.options);
  if (settings.antialiasing != AntiAliasing::none)
    throw UsageError("povray runs POV-Ray without anti-aliasing: compare with aa=none");
  std::filesystem::create_directories(dir);

  // POV-Ray's half: the scene in its language, traced.
  const peers::PovScene pov = peers::pov_scene(scene, recipe.illumination.name, settings);
  const std::filesystem::path pov_file = dir / "scene.pov";
  {
    std::ofstream out = open_output_file(pov_file);
    out << pov.text;
    if (!out) throw std::runtime_error(pov_file.string() + ": cannot write file");
  }
  const peers::PovRun theirs = peers::run_povray(pov_file, dir / "povray.png", scene.image.width,
                                                 scene.image.height, threads);

  // Ours.
  const int repeat = args.get_int("repeat", 3, 1, kMaxRepeat);
  FrameOptions options;
  options.repeat = repeat;
  const Frame frame = render_frame(scene, build_screen_scene(scene), recipe, options);
  const Image8 ours = frame.image();
  write_png(dir / "ours.png", ours);
  if (theirs.image.width != ours.width || theirs.image.height != ours.height)
    throw std::runtime_error("povray wrote a " + std::to_string(theirs.image.width) + "x" +
                             std::to_string(theirs.image.height) + " image");
  write_png(dir / "difference.png",
            with_color_bar(error_heat_map(frame.color(), decoded(theirs.image), ours.width,
                                          ours.height, kDifferenceFullScale),
                           ramp_color_bar("|ours - POV-Ray|", kDifferenceFullScale)));

  const ImageDifference d = difference(ours, theirs.image);
  const RaytraceCounts& n = frame.raytraced->counts;
  const double our_rate = double(n.rays()) / (frame.raytraced->trace_ms / 1000.0);
  const double their_rays = double(theirs.rays + theirs.shadow_rays);
  const double their_rate = theirs.trace_seconds > 0 ? their_rays / theirs.trace_seconds : 0.0;

  nlohmann::ordered_json doc;
  doc["scene"] = scene.source;
  doc["recipe"] = frame.recipe.label();
  doc["threads"] = threads;
  doc["approximations"] = pov.approximations;
  doc["difference"] = {{"mean_steps", {d.mean[0], d.mean[1], d.mean[2]}},
                       {"max_steps", {d.max[0], d.max[1], d.max[2]}},
                       {"pixels_beyond_1_step", d.beyond_one_step},
                       {"pixels_beyond_8_steps", d.beyond_eight_steps},
                       {"pixels", ours.pixels.size()}};
  doc["ours"] = {{"primary", n.primary},
                 {"reflected", n.reflected},
                 {"refracted", n.refracted},
                 {"shadow", n.shadow},
                 {"trace_ms", frame.raytraced->trace_ms},
                 {"rays_per_second", our_rate}};
  doc["povray"] = {{"rays", theirs.rays},
                   {"reflected", theirs.reflected},
                   {"refracted", theirs.refracted},
                   {"shadow", theirs.shadow_rays},
                   {"trace_ms", theirs.trace_seconds * 1000.0},
                   {"rays_per_second", their_rate}};
  write_json_file(dir / "povray.json", doc);

  std::cout << frame.recipe.label() << " against POV-Ray 3.7 on " << scene.source << " ("
            << ours.width << "x" << ours.height << ", " << threads << " threads)\n"
            << "  difference per channel (8-bit steps): mean " << d.mean[0] << ", " << d.mean[1]
            << ", " << d.mean[2] << "; max " << d.max[0] << ", " << d.max[1] << ", " << d.max[2]
            << "; pixels beyond 1 step " << d.beyond_one_step << ", beyond 8 "
            << d.beyond_eight_steps << " of " << ours.pixels.size() << "\n"
            << "  ours:    " << n.rays() << " rays (" << n.primary << " primary, " << n.reflected
            << " reflected, " << n.refracted << " refracted, " << n.shadow << " shadow) in "
            << frame.raytraced->trace_ms << " ms: " << our_rate / 1e6 << " M rays/s\n"
            << "  POV-Ray: " << std::uint64_t(their_rays) << " rays (" << theirs.rays
            << " eye/reflected/refracted, " << theirs.reflected << " reflected, "
            << theirs.refracted << " refracted, " << theirs.shadow_rays << " shadow tests) in "
            << theirs.trace_seconds * 1000.0 << " ms: " << their_rate / 1e6 << " M rays/s\n";
  for (const std::string& a : pov.approximations) std::cout << "  approximated: " << a << "\n";
  std::cout << "  -> " << dir.string() << "/{scene.pov, povray.png, ours.png, difference.png, "
            << "povray.json}\n";
  return kExitOk;
}

}  // namespace

Command povray_command() {
  Command c{{"povray",
             "Trace a scene with our Whitted ray tracer and with POV-Ray 3.7 (Debian's povray) at "
             "the same depth limit, bailout and threads, and compare the images and the rates.",
             "--scene F --out DIR [--raytrace whitted:max-depth=5:min-weight=0.004] "
             "[--illumination blinn|phong|lambert] [--threads 2] [--size WxH] [--repeat 3]",
             {scene_flag(),
              max_texels_flag(),
              size_flag(),
              {"out", "DIR",
               "folder for scene.pov, povray.png, ours.png, difference.png and povray.json", true},
              {"threads", "N", "threads for both tracers (default 2)"},
              repeat_flag(3)}},
            run_povray_command};
  for (const FlagSpec& f : stage_flags(true)) c.spec.flags.push_back(f);
  return c;
}

}  // namespace cgw::cli
