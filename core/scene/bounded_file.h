// Reading a whole file whose size is checked against a limit before a byte is read, so a huge
// or endless input (a FIFO, /dev/zero) is refused instead of exhausting memory or hanging.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace cgw::scene_io {

// Checks that `path` is a regular file of at most `max_bytes` and notes it as an input
// (io/file_guard.h); returns its size. Failures throw as read_bounded_file's do.
std::uintmax_t check_bounded_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                  const std::string& error_file, const std::string& location,
                                  std::string_view what);

// The bytes of `path`. Failures throw SceneError(error_file, location, ...); `what` names the
// file in messages ("the scene file", "OBJ file \"a/b.obj\"").
std::string read_bounded_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                              const std::string& error_file, const std::string& location,
                              std::string_view what);

}  // namespace cgw::scene_io
