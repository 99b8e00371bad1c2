// POV-Ray 3.7 (Debian's povray) run on a scene we wrote (povray_scene.h): the image it traces and
// what it says it did (its render statistics), for `workbench povray`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "io/image.h"

namespace cgw::peers {

struct PovRun {
  Image8 image;                   // sRGB-encoded, as POV-Ray writes it (File_Gamma=sRGB)
  std::uint64_t rays = 0;         // its "Rays": primary, reflected and refracted
  std::uint64_t shadow_rays = 0;  // its "Shadow Ray Tests"
  std::uint64_t reflected = 0, refracted = 0;
  double trace_seconds = 0.0;  // its "Trace Time" (parsing and bounding not included)
  std::string log;             // everything it printed
};

// The povray executable found on PATH, or empty.
std::string find_povray();

// Traces `pov_file` at width x height on `threads` threads, no anti-aliasing, writing the PNG to
// `png_file`. Throws std::runtime_error with POV-Ray's own last lines when it fails or is missing.
PovRun run_povray(const std::filesystem::path& pov_file, const std::filesystem::path& png_file,
                  int width, int height, int threads);

}  // namespace cgw::peers
