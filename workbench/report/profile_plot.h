// One image row's intensities, variant by variant, as a line plot (SVG) and a table (CSV): what
// the eye sees across an edge, e.g. flat shading's steps (Mach bands) against Gouraud's kinks.
// Values are display values (sRGB-encoded, 0..255), luma Y' = 0.299 R' + 0.587 G' + 0.114 B'.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/image.h"

namespace cgw {

struct ProfileLine {
  std::string label;
  std::vector<double> values;  // one per column of the row
};

ProfileLine row_profile(const std::string& label, const Image8& image, int row);
void write_profile_csv(const std::filesystem::path& path, const std::vector<ProfileLine>& lines);
void write_profile_svg(const std::filesystem::path& path, const std::string& title,
                       const std::vector<ProfileLine>& lines);

}  // namespace cgw
