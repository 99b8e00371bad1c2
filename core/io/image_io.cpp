#include "io/image_io.h"

#include <OpenImageIO/imageio.h>

#include <memory>
#include <stdexcept>

#include "io/exr_header_check.h"
#include "io/file_guard.h"

namespace cgw {
namespace {

void write_image(const std::filesystem::path& path, int width, int height, int channels,
                 OIIO::TypeDesc type, const void* data) {
  check_output_path(path);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path.string());
  if (!out) {
    throw std::runtime_error(path.string() + ": cannot write this image format (" +
                             OIIO::geterror() + ")");
  }
  OIIO::ImageSpec spec(width, height, channels, type);
  if (!out->open(path.string(), spec) || !out->write_image(type, data) || !out->close()) {
    throw std::runtime_error(path.string() + ": cannot write image: " + out->geterror());
  }
}

std::unique_ptr<OIIO::ImageInput> open_image(const std::filesystem::path& path) {
  note_input_file(path);
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error(path.string() + ": cannot read image: " + OIIO::geterror());
  return in;
}

}  // namespace

void write_png(const std::filesystem::path& path, const Image8& image) {
  static_assert(sizeof(Rgb8) == 3, "Rgb8 must be tightly packed");
  write_image(path, image.width, image.height, 3, OIIO::TypeDesc::UINT8, image.pixels.data());
}

ImageHeader read_image_header(const std::filesystem::path& path) {
  ImageHeader header;
  if (const auto problem = openexr_header_problem(path)) {
    header.error = "a corrupt OpenEXR file: " + *problem;
    return header;
  }
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path.string());
  if (!in) {
    header.error = OIIO::geterror();
    if (header.error.empty()) header.error = "not an image file OpenImageIO can read";
    return header;
  }
  note_input_file(path);
  header.width = in->spec().width;
  header.height = in->spec().height;
  header.channels = in->spec().nchannels;
  return header;
}

Image8 read_png(const std::filesystem::path& path) {
  auto in = open_image(path);
  const OIIO::ImageSpec& spec = in->spec();
  Image8 image(spec.width, spec.height);
  std::vector<std::uint8_t> raw(std::size_t(spec.width) * std::size_t(spec.height) *
                                std::size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data())) {
    throw std::runtime_error(path.string() + ": cannot read image: " + in->geterror());
  }
  const std::size_t nc = std::size_t(spec.nchannels);
  for (std::size_t k = 0; k < image.pixels.size(); ++k) {
    const std::uint8_t* p = &raw[k * nc];
    image.pixels[k] = nc >= 3 ? Rgb8{p[0], p[1], p[2]} : Rgb8{p[0], p[0], p[0]};
  }
  return image;
}

void write_uint32_image(const std::filesystem::path& path, int width, int height,
                        const std::vector<std::uint32_t>& values) {
  write_image(path, width, height, 1, OIIO::TypeDesc::UINT32, values.data());
}

std::vector<std::uint32_t> read_uint32_image(const std::filesystem::path& path, int& width,
                                             int& height) {
  auto in = open_image(path);
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  std::vector<std::uint32_t> values(std::size_t(width) * std::size_t(height));
  if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT32, values.data())) {
    throw std::runtime_error(path.string() + ": cannot read image: " + in->geterror());
  }
  return values;
}

void write_float_image(const std::filesystem::path& path, int width, int height,
                       const std::vector<float>& values) {
  write_image(path, width, height, 1, OIIO::TypeDesc::FLOAT, values.data());
}

}  // namespace cgw
