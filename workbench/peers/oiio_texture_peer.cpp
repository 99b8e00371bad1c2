#include "peers/oiio_texture_peer.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <stdexcept>

#include "texture/mip_pyramid.h"
#include "texture/textured_pixels.h"

namespace cgw::peers {
namespace {

using OIIO::TextureOpt;

constexpr int kTileSide = 64;
constexpr int kMipmapLevels = 1;  // Imf::MIPMAP_LEVELS
constexpr int kRoundDown = 0;     // Imf::ROUND_DOWN: level k+1 is floor(w_k / 2), as ours
// The tile cache holds every tile of the bench's textures (a 2048² RGBA float pyramid is 85 MiB),
// so repeats time filtering, not reading.
constexpr float kCacheMegabytes = 2048.0f;

TextureOpt::Wrap oiio_wrap(const TextureSampling& sampling, WrapMode mode) {
  switch (mode) {
    case WrapMode::repeat:
      return TextureOpt::WrapPeriodic;
    case WrapMode::mirrored_repeat:
      return TextureOpt::WrapMirror;
    case WrapMode::clamp_to_edge:
      return TextureOpt::WrapClamp;
    case WrapMode::clamp_to_border:
      if (sampling.border != glm::vec4(0, 0, 0, 0) && sampling.border != glm::vec4(0, 0, 0, 1)) {
        throw std::runtime_error("OpenImageIO's TextureSystem has no border colour but black");
      }
      return TextureOpt::WrapBlack;
  }
  return TextureOpt::WrapPeriodic;
}

// Level 0 first, then each smaller level appended as a MIP level of the same OpenEXR file
// (OIIO 2.4 writes MIP levels to OpenEXR, not to TIFF; sizes round down, as ours do).
void write_pyramid(const std::vector<TextureLevel>& levels, const std::filesystem::path& file) {
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out)
    throw std::runtime_error("OpenImageIO: cannot write " + file.string() + ": " +
                             OIIO::geterror());
  if (!out->supports("tiles") || !out->supports("mipmap")) {
    throw std::runtime_error("OpenImageIO: " + file.string() +
                             ": the format has no tiled MIP-maps");
  }
  for (std::size_t k = 0; k < levels.size(); ++k) {
    OIIO::ImageSpec spec(levels[k].width, levels[k].height, 4, OIIO::TypeDesc::FLOAT);
    spec.tile_width = spec.tile_height = kTileSide;
    spec.attribute("compression", "none");
    spec.attribute("openexr:levelmode", kMipmapLevels);
    spec.attribute("openexr:roundingmode", kRoundDown);
    spec.attribute("textureformat", "Plain Texture");
    const auto mode = k == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendMIPLevel;
    if (!out->open(file.string(), spec, mode) ||
        !out->write_image(OIIO::TypeDesc::FLOAT, levels[k].texels.data())) {
      throw std::runtime_error("OpenImageIO: cannot write " + file.string() + ": " +
                               out->geterror());
    }
  }
  if (!out->close())
    throw std::runtime_error("OpenImageIO: cannot write " + file.string() + ": " + out->geterror());
}

}  // namespace

std::optional<OiioMode> oiio_mode(const std::string& filter) {
  static const std::map<std::string, OiioMode> modes = {
      {"nearest", {"closest/NoMIP", true, TextureOpt::InterpClosest, TextureOpt::MipModeNoMIP}},
      {"bilinear", {"bilinear/NoMIP", true, TextureOpt::InterpBilinear, TextureOpt::MipModeNoMIP}},
      {"nearest-mip-nearest",
       {"closest/OneLevel", true, TextureOpt::InterpClosest, TextureOpt::MipModeOneLevel}},
      {"linear-mip-nearest",
       {"bilinear/OneLevel", true, TextureOpt::InterpBilinear, TextureOpt::MipModeOneLevel}},
      {"nearest-mip-linear",
       {"closest/Trilinear", true, TextureOpt::InterpClosest, TextureOpt::MipModeTrilinear}},
      {"trilinear",
       {"bilinear/Trilinear", true, TextureOpt::InterpBilinear, TextureOpt::MipModeTrilinear}},
      {"aniso", {"bilinear/Aniso", true, TextureOpt::InterpBilinear, TextureOpt::MipModeAniso}},
      {"ripmap", {"bilinear/Aniso", false, TextureOpt::InterpBilinear, TextureOpt::MipModeAniso}},
      {"sat", {"bilinear/Aniso", false, TextureOpt::InterpBilinear, TextureOpt::MipModeAniso}},
      {"ewa", {"bilinear/Aniso", false, TextureOpt::InterpBilinear, TextureOpt::MipModeAniso}},
  };
  const auto found = modes.find(filter);
  if (found == modes.end()) return std::nullopt;
  return found->second;
}

// OpenImageIO 2.4's TextureSystem::destroy frees its object through the wrong type
// (AddressSanitizer reports a new-delete type mismatch inside libOpenImageIO), so the process keeps
// one private system for good and every peer empties its cache of the peer's files when it is done.
static OIIO::TextureSystem& process_texture_system() {
  static OIIO::TextureSystem* const system = [] {
    OIIO::TextureSystem* made = OIIO::TextureSystem::create(/*shared=*/false);
    if (made == nullptr) throw std::runtime_error("OpenImageIO: cannot create a TextureSystem");
    made->attribute("max_memory_MB", kCacheMegabytes);
    return made;
  }();
  return *system;
}

struct OiioTexturePeer::State {
  OIIO::TextureSystem* system = nullptr;
  std::vector<OIIO::ustring> files;  // per scene texture
  std::vector<TextureSampling> sampling;
  ~State() {
    if (system == nullptr) return;
    for (const OIIO::ustring& file : files) system->invalidate(file, /*force=*/true);
  }
};

OiioTexturePeer::OiioTexturePeer(const std::vector<Texture>& textures,
                                 const std::filesystem::path& temp_dir)
    : state_(std::make_unique<State>()) {
  std::filesystem::create_directories(temp_dir);
  for (std::size_t t = 0; t < textures.size(); ++t) {
    oiio_wrap(textures[t].sampling,
              textures[t].sampling.wrap_s);  // refuse what OIIO cannot do, early
    oiio_wrap(textures[t].sampling, textures[t].sampling.wrap_t);
    const std::filesystem::path file = temp_dir / ("texture_" + std::to_string(t) + ".exr");
    write_pyramid(build_mip_levels(textures[t], MipBuildOptions{}), file);
    state_->files.emplace_back(file.string());
    state_->sampling.push_back(textures[t].sampling);
  }
  state_->system = &process_texture_system();
}

OiioTexturePeer::~OiioTexturePeer() = default;

TexturedFrame OiioTexturePeer::render(const Scene& scene, const ScreenScene& screen,
                                      const VisibilityFrame& visible, const std::string& filter,
                                      const OptionValues& options, int threads) const {
  const std::optional<OiioMode> mode = oiio_mode(filter);
  if (!mode)
    throw std::runtime_error("OpenImageIO: no TextureSystem mode for texture filter " + filter);
  OIIO::TextureSystem& ts = *state_->system;
  threads = std::clamp(threads, 1, kMaxTextureThreads);

  // Per texture one TextureOpt (its wrap modes), per thread one Perthread: all made before the
  // clock.
  std::vector<TextureOpt> opts(state_->files.size());
  std::vector<OIIO::TextureSystem::TextureHandle*> handles(state_->files.size());
  for (std::size_t t = 0; t < opts.size(); ++t) {
    opts[t].interpmode = static_cast<TextureOpt::InterpMode>(mode->interp);
    opts[t].mipmode = static_cast<TextureOpt::MipMode>(mode->mip);
    opts[t].swrap = oiio_wrap(state_->sampling[t], state_->sampling[t].wrap_s);
    opts[t].twrap = oiio_wrap(state_->sampling[t], state_->sampling[t].wrap_t);
    const auto max_aniso = options.find("max-aniso");
    if (max_aniso != options.end()) opts[t].anisotropic = std::stoi(max_aniso->second);
    handles[t] = ts.get_texture_handle(state_->files[t]);
    if (handles[t] == nullptr || !ts.good(handles[t])) {
      throw std::runtime_error("OpenImageIO: cannot open " + state_->files[t].string() + ": " +
                               ts.geterror());
    }
  }
  struct ThreadInfos {  // destroyed however the loop ends
    OIIO::TextureSystem& ts;
    std::vector<OIIO::TextureSystem::Perthread*> infos;
    ~ThreadInfos() {
      for (auto* p : infos) ts.destroy_thread_info(p);
    }
  } thread_infos{ts, {}};
  for (int t = 0; t < threads; ++t) thread_infos.infos.push_back(ts.create_thread_info());
  const std::vector<OIIO::TextureSystem::Perthread*>& perthread = thread_infos.infos;
  std::vector<std::vector<TextureOpt>> thread_opts(perthread.size(),
                                                   opts);  // OIIO may write into them
  struct alignas(64) Counts {                              // per thread, a cache line each
    std::uint64_t samples = 0, failures = 0;
  };
  std::vector<Counts> counts(perthread.size());

  TexturedFrame f = blank_textured_frame(scene, visible);
  const auto mappings = surface_mappings(scene, screen);
  const auto t_start = std::chrono::steady_clock::now();
  for_each_textured_run(
      visible, mappings, Derivatives::analytic, threads,
      [&](int th, std::size_t first, PolygonId id, const FootprintRun& footprints) {
        const std::size_t t = static_cast<std::size_t>(th);
        const Polygon& p = scene.polygons[id - 1];
        const std::size_t tex = static_cast<std::size_t>(p.texture);
        for (std::size_t m = 0; m < footprints.size(); ++m) {
          const Footprint fp = footprints[m];
          glm::vec4 texel(0.0f);
          if (!ts.texture(handles[tex], perthread[t], thread_opts[t][tex],
                          static_cast<float>(fp.uv.x), static_cast<float>(fp.uv.y),
                          static_cast<float>(fp.duv_dx.x), static_cast<float>(fp.duv_dx.y),
                          static_cast<float>(fp.duv_dy.x), static_cast<float>(fp.duv_dy.y), 4,
                          &texel[0])) {
            ++counts[t].failures;
          }
          f.color[first + m] = combine(p.texture_combine, p.color, texel);
          f.textured[first + m] = 1;
        }
        counts[t].samples += footprints.size();
      });
  f.sample_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  std::uint64_t total = 0, failed = 0;
  for (const Counts& c : counts) total += c.samples, failed += c.failures;
  if (failed > 0)
    throw std::runtime_error("OpenImageIO: " + std::to_string(failed) +
                             " lookups failed: " + ts.geterror());
  f.counters.set("texture/samples", static_cast<double>(total));
  return f;
}

}  // namespace cgw::peers
