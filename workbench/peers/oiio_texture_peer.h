// OpenImageIO's TextureSystem (Debian's libopenimageio-dev 2.4) as a peer for the texture bench:
// the same texels, the same per-pixel uv and derivatives, the same loop as our filters
// (for_each_textured_run), with TextureSystem::texture() in place of TextureFilter::sample().
//   1. each scene texture is written as a tiled, MIP-mapped float OpenEXR file of the levels
//      our mip filters build by default (box, linear light), into a temporary folder the caller
//      names, so the two differ only in how they filter;
//   2. one private TextureSystem with a tile cache large enough to hold every tile, so after
//      the first frame only filtering is timed;
//   3. our filter names map to OIIO's modes (interpmode x mipmode): see oiio_mode().
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/options.h"
#include "texture/textured_render.h"

namespace cgw::peers {

// The TextureSystem mode standing in for one of our filters.
struct OiioMode {
  std::string name;       // "bilinear/trilinear" = interpolation/MIP mode, as OIIO names them
  bool matching = false;  // false: OIIO has no such filter; its aniso mode does the same job
  int interp = 0;         // TextureOpt::InterpMode
  int mip = 0;            // TextureOpt::MipMode
};
// nullopt for a filter name we do not know. ripmap, sat and ewa get OIIO's aniso, marked inexact.
std::optional<OiioMode> oiio_mode(const std::string& filter);

class OiioTexturePeer {
 public:
  // Writes the textures' files under `temp_dir` (created; the caller removes it). Throws
  // std::runtime_error when OIIO cannot write or open them, or for a texture whose wrap OIIO
  // cannot do (clamp-to-border with a border colour other than black).
  OiioTexturePeer(const std::vector<Texture>& textures, const std::filesystem::path& temp_dir);
  ~OiioTexturePeer();
  OiioTexturePeer(const OiioTexturePeer&) = delete;
  OiioTexturePeer& operator=(const OiioTexturePeer&) = delete;

  // Every textured pixel through OIIO's mode for `filter`; `options` complete (resolve_options),
  // max-aniso read for aniso. sample_ms times the loop as render_textured does; counters hold
  // texture/samples only (OIIO does not say how many texels it read).
  TexturedFrame render(const Scene& scene, const ScreenScene& screen,
                       const VisibilityFrame& visible, const std::string& filter,
                       const OptionValues& options, int threads) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace cgw::peers
