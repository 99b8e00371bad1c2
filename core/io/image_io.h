// Writing (and reading back, for tests and tools) the workbench's image files through
// OpenImageIO. Failures throw std::runtime_error naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/image.h"

namespace cgw {

void write_png(const std::filesystem::path& path, const Image8& image);

// An image file's size from its header alone (no texel is read), or the reader's error.
struct ImageHeader {
  int width = 0, height = 0, channels = 0;
  std::string error;  // empty when the header was read
};
ImageHeader read_image_header(const std::filesystem::path& path);
Image8 read_png(const std::filesystem::path& path);

// One 32-bit unsigned integer channel (polygon ids), e.g. a TIFF.
void write_uint32_image(const std::filesystem::path& path, int width, int height,
                        const std::vector<std::uint32_t>& values);
std::vector<std::uint32_t> read_uint32_image(const std::filesystem::path& path, int& width,
                                             int& height);

// One float channel (depth), e.g. an OpenEXR file.
void write_float_image(const std::filesystem::path& path, int width, int height,
                       const std::vector<float>& values);

}  // namespace cgw
