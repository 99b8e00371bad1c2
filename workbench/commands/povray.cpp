// workbench povray: our Whitted ray tracer and POV-Ray 3.7 on the same scene, the same limits,
// the same threads: both images, their difference, and both rates.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "color/srgb.h"
#include "commands/commands.h"
#include "commands/recipe_args.h"
#include "frame/render_frame.h"
#include "io/file_guard.h"
#include "io/image_io.h"
#include "measure/image_error.h"
#include "measure/visualize.h"
#include "peers/embree_world_peer.h"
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

// Rays per second of `cast` over `rays` on `threads` threads (contiguous shares), the median of
// three rounds.
template <typename Cast>
double rays_per_second(const std::vector<LoggedRay>& rays, int threads, Cast&& cast) {
  std::vector<double> rates;
  for (int round = 0; round < 3; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::jthread> workers;
    const std::size_t n = rays.size(),
                      share = (n + std::size_t(threads) - 1) / std::size_t(threads);
    for (std::size_t begin = 0; begin < n; begin += share) {
      workers.emplace_back([&, begin] {
        for (std::size_t k = begin; k < std::min(n, begin + share); ++k) cast(rays[k]);
      });
    }
    workers.clear();  // joins
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(s > 0 ? double(n) / s : 0.0);
  }
  std::sort(rates.begin(), rates.end());
  return rates[1];
}

// Where a ray leaving a surface starts for Embree, which knows no polygon to exclude: a small
// offset along it, relative to the scene's size.
constexpr double kEmbreeRelativeOffset = 1e-5;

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
  const ScreenScene screen = build_screen_scene(scene);
  const Frame frame = render_frame(scene, screen, recipe, options);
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

  // The physical anchor: every ray the frame asked its caster, through our caster alone and
  // through Embree 3 (rtcIntersect1, rtcOccluded1), on the same threads.
  const std::vector<LoggedRay> rays = frame_rays(scene, screen, frame);
  const auto caster = make_world_caster(settings.caster, scene);
  const double caster_rate = rays_per_second(rays, threads, [&](const LoggedRay& r) {
    WorldRayCounts c;
    if (r.occlusion) return void(caster->occluded(r.ray, c));
    (void)caster->closest(r.ray, c);
  });
  double embree_rate = 0.0;
  if (const auto embree = peers::make_embree_world_scene(caster->triangles())) {
    double size = 1.0;
    for (const Polygon& p : scene.polygons) {
      for (const glm::dvec3& v : p.vertices)
        size = std::max({size, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    }
    std::vector<LoggedRay> offset = rays;
    for (LoggedRay& r : offset) {
      if (r.ray.exclude != kBackgroundId)
        r.ray.t_min = std::max(r.ray.t_min, kEmbreeRelativeOffset * size);
    }
    embree_rate = rays_per_second(offset, threads, [&](const LoggedRay& r) {
      if (r.occlusion) return void(embree->occluded(r.ray));
      (void)embree->closest(r.ray);
    });
  }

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
  doc["same_rays"] = {{"rays", rays.size()},
                      {"our_caster_rays_per_second", caster_rate},
                      {"embree_rays_per_second", embree_rate}};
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
  std::cout << "  the frame's " << rays.size() << " rays (eye, reflected, refracted, shadow) cast "
            << "alone: our " << settings.caster << " caster " << caster_rate / 1e6
            << " M rays/s, Embree 3 "
            << (embree_rate > 0 ? std::to_string(embree_rate / 1e6) + " M rays/s"
                                : std::string("not built in"))
            << "\n";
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
