// The one interface of the texture-filtering family: given a pixel's footprint in texture space
// (its centre's (u, v) and their screen derivatives), say what colour the texture has there.
// A filter is created for one texture and builds what it needs up front (mip levels, ripmap,
// summed-area table), reports that memory, and counts every texel it reads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/options.h"
#include "texture/footprint.h"
#include "texture/texel_sampling.h"
#include "texture/texture.h"

namespace cgw {

struct SampleCounters {
  FetchCount fetches;
  std::uint64_t probes = 0;  // lookups into a level (bilinear/trilinear probes, SAT rectangles)
  float lod = 0.0f;          // the level of detail the last sample used (0 when none applies)
};

// What sample_run gives back, per sample of the run, into the caller's arrays (a frame's own
// images, so that nothing is copied): the filtered texel, the texels it read and its LOD; and
// the run's probes, summed. Every entry is written.
struct RunResults {
  std::span<glm::vec4> texels;
  std::span<std::uint32_t> fetches;
  std::span<float> lod;
  std::uint64_t probes = 0;
  // Sample k as sample() gave it.
  void record(std::size_t k, const glm::vec4& texel, const SampleCounters& c) {
    texels[k] = texel;
    fetches[k] = static_cast<std::uint32_t>(c.fetches.texels);
    lod[k] = c.lod;
    probes += c.probes;
  }
};

class TextureFilter {
 public:
  virtual ~TextureFilter() = default;
  // Linear RGBA; wrap modes and border colour come from the texture.
  virtual glm::vec4 sample(const Footprint& footprint, SampleCounters& counters) const = 0;
  // sample() for each of a run of footprints (neighbouring pixels), with the same results, into
  // `out` (as long as the run). The default calls sample(); a filter whose setup per sample ends
  // in a long dependency chain (log2 for the LOD, then the level's address) overrides it to set
  // up a batch of samples first and read their texels after, so that the reads overlap.
  virtual void sample_run(const FootprintRun& footprints, RunResults& out) const;
  // Bytes of everything the filter reads (base level included).
  virtual std::size_t memory_bytes() const = 0;
};

// The one-level filters' run (nearest, bilinear): sample_nearest or sample_bilinear at each
// footprint's uv, one probe each, compiled per instruction set (common/vector_clones.h).
enum class LevelLookup { nearest, bilinear };
void sample_level_run(const TextureLevel& level, const TextureSampling& sampling,
                      LevelLookup lookup, const FootprintRun& footprints, RunResults& out) noexcept;

struct TextureFilterInfo {
  std::string name;     // registry key, as typed on the command line and in scene files
  std::string summary;  // one line for `list`
  std::vector<OptionSpec> options = {};
  // Receives options checked and completed with defaults by resolve_options(). The texture must
  // outlive the filter.
  std::function<std::unique_ptr<TextureFilter>(const OptionValues&, const Texture&)> create = {};
  bool is_reference = false;  // none is: the family's reference is the truth
};

// Options shared by the filters that use a level of detail, and their parsing.
std::vector<OptionSpec> lod_option_specs();
LodOptions parse_lod_options(const std::string& owner, const OptionValues& values);

}  // namespace cgw
