#include "io/exr_header_check.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

namespace cgw {
namespace {

constexpr std::uint32_t kMagic = 20000630;         // 0x762f3101, little-endian on disk
constexpr std::uint32_t kMultipartBit = 1u << 12;  // version field flags (OpenEXR file layout)
constexpr std::size_t kMaxNameBytes = 256;
constexpr std::size_t kMaxHeaderBytes = 1u << 20;  // only the headers are read here

std::uint32_t little_endian_u32(const std::vector<unsigned char>& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
         std::uint32_t(b[at + 3]) << 24;
}

std::vector<unsigned char> head_of(const std::filesystem::path& path, std::size_t max_bytes,
                                   std::uintmax_t& file_size) {
  std::error_code error;
  file_size = std::filesystem::file_size(path, error);
  if (error) file_size = 0;
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes(
      static_cast<std::size_t>(std::min<std::uintmax_t>(file_size, max_bytes)));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

// A zero-terminated name at `at`; empty optional when there is none within kMaxNameBytes.
std::optional<std::string> name_at(const std::vector<unsigned char>& b, std::size_t& at) {
  std::string name;
  while (at < b.size() && b[at] != 0) {
    if (name.size() == kMaxNameBytes) return std::nullopt;
    name.push_back(static_cast<char>(b[at++]));
  }
  if (at >= b.size()) return std::nullopt;
  ++at;  // the terminator
  return name;
}

}  // namespace

std::optional<std::string> openexr_header_problem(const std::filesystem::path& path) {
  std::uintmax_t file_size = 0;
  const std::vector<unsigned char> b = head_of(path, kMaxHeaderBytes, file_size);
  if (b.size() < 4 || little_endian_u32(b, 0) != kMagic) return std::nullopt;  // another format
  if (b.size() < 8) return "its version field is cut off";
  const bool multipart = (little_endian_u32(b, 4) & kMultipartBit) != 0;
  std::size_t at = 8;
  for (int header = 0;; ++header) {
    for (int attribute = 0;; ++attribute) {
      if (at >= b.size()) return "its header " + std::to_string(header) + " does not end";
      if (b[at] == 0) {  // the end of this header
        ++at;
        break;
      }
      const auto name = name_at(b, at);
      const auto type = name ? name_at(b, at) : std::nullopt;
      if (!name || !type || at + 4 > b.size()) {
        return "attribute " + std::to_string(attribute) + " of header " + std::to_string(header) +
               " is cut off";
      }
      const std::uint32_t size = little_endian_u32(b, at);
      at += 4;
      if (size > file_size - std::min<std::uintmax_t>(at, file_size)) {
        return "attribute \"" + *name + "\" claims " + std::to_string(size) +
               " bytes where the file has " +
               std::to_string(file_size - std::min<std::uintmax_t>(at, file_size)) + " left";
      }
      at += size;
    }
    // A multi-part file lists headers until an empty one; a single-part file has one.
    if (!multipart || (at < b.size() && b[at] == 0)) return std::nullopt;
  }
}

}  // namespace cgw
