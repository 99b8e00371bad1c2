// workbench bench --family texture --scale: texture filtering at scale, against llvmpipe and
// OpenImageIO. A 2048² texture on the grazing plane at 1024x768
// (scenes/bench/texture_scale.json), and for every filter, in one run:
//   1. the truth once (supersampled, its time reported),
//   2. --repeat (5) rounds, each one frame of every renderer in turn (so that all of them meet
//      the same load on a shared machine, and a slow spell does not fall on one of them alone):
//      llvmpipe (OSMesa, LP_NUM_THREADS=2, filter hacks off) for the filters GL has, after an
//      untimed frame that warms its caches, its anisotropic filter on every
//      --gl-aniso-stride-th row if asked; ours, the frame's sampling loop with --threads
//      threads (2), eight samples per vector step where the CPU has AVX-512 and four elsewhere
//      (--lanes 4: four anyway, to see what a CPU without it gets); OpenImageIO's TextureSystem
//      in its mode for the filter, the same loop and threads. Each one's rate is from its median
//      frame.
//   3. RMSE of each against the same truth, then the table, the targets and scale.json/.csv.
// --quick shrinks it to a smoke test: the texture and the image at 1/8 of their sides.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <tuple>

#include "commands/commands.h"
#include "common/vector_clones.h"
#include "gl/gl_texture_peer.h"
#include "gl/gl_texture_timing.h"
#include "gl/osmesa_context.h"
#include "peers/oiio_texture_peer.h"
#include "report/texture_scale_report.h"
#include "scene/scene_loader.h"
#include "texture/texture_experiment.h"

namespace cgw::cli {
namespace {

constexpr const char* kScaleScene = "scenes/bench/texture_scale.json";
constexpr int kQuickDivisor = 8;  // --quick: texture and image sides / 8
// The truth: 32 x 32 sub-samples per pixel, not the texture command's 16 x 16. Near the horizon
// a pixel covers thousands of texels; 32 x 32 moved every RMSE here by at most 0.003 against
// 16 x 16 (docs/texture.md) and costs about 12 s, once per run.
constexpr int kScaleSupersample = 32;
constexpr int kQuickSupersample = 4;
constexpr int kScaleRepeat = 5;  // medians of 5: the shared machine is noisy
// llvmpipe draws one untimed frame before each timed one: in turns with ours and OIIO's its
// texture has left the caches, and back to back its frames find it there. Ours builds its
// levels right before its timed frame.
constexpr int kWarmFrames = 1;
constexpr int kLlvmpipeThreads = 2;  // llvmpipe with as many threads as ours
constexpr int kDefaultThreads = 2;   // ours and OIIO's, to match
// Whole frames. llvmpipe's anisotropic filter took minutes per frame when drawn into OSMesa's own
// buffer with the upper-left origin (the plain peer's setup); into the framebuffer object the
// timed draw uses it takes a second or two at 1024x768 (docs/texture.md). --gl-aniso-stride
// samples rows for a machine where it is slow.
constexpr int kDefaultAnisoStride = 1;
constexpr int kMaxStride = 4096;

// OIIO's texture files live here while the bench runs, whatever way it ends. Declared before the
// peer, so the peer (and its open files) goes first.
struct TemporaryFolder {
  std::filesystem::path path;
  explicit TemporaryFolder(std::filesystem::path p) : path(std::move(p)) {}
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
};

void shrink_for_quick(Scene& scene) {
  scene.image.width = std::max(1, scene.image.width / kQuickDivisor);
  scene.image.height = std::max(1, scene.image.height / kQuickDivisor);
  for (TextureDesc& t : scene.textures) {
    if (t.procedural == ProceduralKind::none) continue;
    t.width = std::max(1, t.width / kQuickDivisor);
    t.height = std::max(1, t.height / kQuickDivisor);
    t.cells = std::max(1, t.cells / kQuickDivisor);  // the same texels per square
  }
}

ImageError error_against_truth(const std::vector<glm::vec3>& color,
                               const std::vector<std::uint8_t>& drawn, const TexturedFrame& truth) {
  std::vector<std::uint8_t> mask(drawn.size());
  for (std::size_t k = 0; k < mask.size(); ++k) mask[k] = drawn[k] && truth.textured[k];
  return image_error(color, truth.color, mask, truth.width, truth.height);
}

// The frames of one renderer, timed one per round, and what its last frame shows.
struct Timed {
  std::vector<double> ms;
  TexturedFrame frame;
};

ScaleMeasure summarize(const Timed& t, const TexturedFrame& truth) {
  ScaleMeasure m;
  m.ran = true;
  m.frame_ms = t.ms;
  m.samples = t.frame.counters.get("texture/samples");
  m.error = error_against_truth(t.frame.color, t.frame.textured, truth);
  return m;
}

ScaleMeasure summarize_llvmpipe(const gl::GlTexturedTiming& t, const TextureExperiment& e,
                                int stride, const TexturedFrame& ours,
                                std::optional<ImageError>& ours_on_rows) {
  ScaleMeasure m;
  m.ran = true;
  m.frame_ms = t.frame_ms;
  m.samples = static_cast<double>(t.samples);
  m.error = error_against_truth(t.linear, t.covered, e.truth);
  if (stride > 1) {
    std::vector<std::uint8_t> rows_mask(ours.textured.size());
    for (std::size_t k = 0; k < rows_mask.size(); ++k) {
      rows_mask[k] = ours.textured[k] && t.row_drawn[k / std::size_t(t.width)];
    }
    ours_on_rows = error_against_truth(ours.color, rows_mask, e.truth);
    std::size_t drawn = 0;
    for (std::uint8_t r : t.row_drawn) drawn += r;
    m.note = "one row in " + std::to_string(stride) + " (" + std::to_string(drawn) + " of " +
             std::to_string(t.height) + " rows, one scissored pass each), " +
             std::to_string(t.samples) + " pixels";
  }
  return m;
}

}  // namespace

int run_texture_scale_bench(const Args& args) {
  const std::filesystem::path dir = args.require("out");
  const bool quick = args.has("quick");
  const int repeat = args.get_int("repeat", quick ? 1 : kScaleRepeat, 1, kMaxRepeat);
  const int threads = args.get_int("threads", kDefaultThreads, 1, kMaxTextureThreads);
  const int supersample = args.get_int("supersample", quick ? kQuickSupersample : kScaleSupersample,
                                       1, kMaxSupersample);
  const int aniso_stride = args.get_int("gl-aniso-stride", kDefaultAnisoStride, 1, kMaxStride);
  const int lanes = args.get_int("lanes", 8, 4, 8);
  if (lanes != 4 && lanes != 8) throw UsageError("--lanes: 4 or 8, not " + std::to_string(lanes));
  const auto choices = parse_texture_choices(args.get("algo").value_or("all"));
  for (const TextureChoice& c : choices) {
    if (c.filter.empty())
      throw UsageError("--scale: name the filters; 'scene' has no single filter to time");
  }
  const std::vector<std::string> files = split_list(args.get("scenes").value_or(kScaleScene));
  if (files.size() != 1)
    throw UsageError("--scale: one scene (--scenes F), not " + std::to_string(files.size()));
  if (!std::filesystem::exists(files[0]))
    throw UsageError("--scale: no " + files[0] + " here; give --scenes");
  Scene scene = load_cli_scene_file(args, files[0]);
  if (quick) shrink_for_quick(scene);
  if (auto size = args.get("size"))
    std::tie(scene.image.width, scene.image.height) = parse_size(*size);
  gl::set_llvmpipe_threads(kLlvmpipeThreads);
  const WideLanesAllowed lanes_for_run(lanes == 8);

  std::cerr << "bench scale: truth " << supersample << "x" << supersample << "\n";
  const auto t_truth = std::chrono::steady_clock::now();
  const TextureExperiment e = prepare_texture_experiment(scene, supersample);
  ScaleRun run;
  run.truth_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_truth).count();
  run.scene = scene.source;
  run.width = e.truth.width;
  run.height = e.truth.height;
  if (!e.textures.empty()) {
    run.texture_width = e.textures.front().base().width;
    run.texture_height = e.textures.front().base().height;
  }
  run.supersample = supersample;
  run.truth_label = e.truth_label();
  run.threads = threads;
  run.lanes = vector_lanes();  // --lanes 8 gives four where the CPU lacks AVX-512
  const char* lp = std::getenv("LP_NUM_THREADS");
  run.llvmpipe_threads = lp != nullptr ? lp : "?";

  std::filesystem::create_directories(dir);
  const TemporaryFolder oiio_dir(dir / "oiio_textures");
  const peers::OiioTexturePeer oiio(e.textures, oiio_dir.path);
  for (const TextureChoice& choice : choices) {
    const TextureFilterInfo& info = TextureFilterRegistry::instance().get(choice.filter);
    const OptionValues options = resolve_options(info.name, info.options, choice.options);
    ScaleRow row;
    row.label = choice.label;
    const auto oiio_mode = peers::oiio_mode(choice.filter);
    const bool with_gl = gl::gl_has_filter(choice.filter);
    const int stride = choice.filter == "aniso" ? aniso_stride : 1;
    std::cerr << "bench scale: " << choice.label << ": " << repeat << " rounds of"
              << (with_gl ? " llvmpipe" : "") << (with_gl && stride > 1 ? " (rows sampled)" : "")
              << " ours" << (oiio_mode ? " OpenImageIO " + oiio_mode->name : std::string()) << "\n";
    Timed ours, theirs;
    const auto ours_and_oiio = [&] {
      ours.frame = render_textured(
          scene, e.screen, e.visible, e.textures,
          {choice.filter, options, FilterChoice{}.fallback, Derivatives::analytic, threads});
      ours.ms.push_back(ours.frame.sample_ms);
      if (!oiio_mode) return;
      theirs.frame = oiio.render(scene, e.screen, e.visible, choice.filter, options, threads);
      theirs.ms.push_back(theirs.frame.sample_ms);
    };
    std::optional<gl::GlTexturedTiming> gl_timing;
    if (with_gl) {
      gl_timing = gl::time_textured_gl(scene, e.screen, e.textures, choice.filter, options,
                                       {repeat, stride, kWarmFrames}, ours_and_oiio);
    } else {
      for (int r = 0; r < repeat; ++r) ours_and_oiio();
    }
    row.ours = summarize(ours, e.truth);
    row.fetches_per_sample = ours.frame.counters.get("texture/texel_fetches_per_sample");
    if (oiio_mode) {
      row.oiio = summarize(theirs, e.truth);
      row.oiio.mode = oiio_mode->name;
      row.oiio_matching = oiio_mode->matching;
    }
    if (gl_timing) {
      row.llvmpipe =
          summarize_llvmpipe(*gl_timing, e, stride, ours.frame, row.ours_on_llvmpipe_rows);
      row.llvmpipe.mode = choice.filter;
      run.renderer = gl_timing->renderer;
    }
    run.rows.push_back(std::move(row));
  }

  const std::vector<ScaleTarget> targets = scale_targets(run);
  print_scale_table(std::cout, run);
  print_scale_targets(std::cout, targets);
  write_json_file(dir / "scale.json", scale_json(run, targets));
  write_scale_csv(dir / "scale.csv", run);
  std::cout << "wrote " << (dir / "scale.json").string() << ", scale.csv\n";
  return kExitOk;
}

}  // namespace cgw::cli
