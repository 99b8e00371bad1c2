#include "scene/bounded_file.h"

#include <fstream>
#include <system_error>

#include "io/file_guard.h"
#include "scene/scene_loader.h"

namespace cgw::scene_io {

std::uintmax_t check_bounded_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                  const std::string& error_file, const std::string& location,
                                  std::string_view what) {
  const auto fail = [&](const std::string& message) -> void {
    throw SceneError(error_file, location, std::string(what) + " " + message);
  };
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    fail("cannot be opened: " +
         (error ? error.message()
                : std::make_error_code(std::errc::no_such_file_or_directory).message()));
  }
  if (std::filesystem::is_directory(status)) fail("is a directory, not a file");
  if (!std::filesystem::is_regular_file(status)) fail("is not a regular file");

  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) fail("cannot be opened: " + error.message());
  if (size > max_bytes) {
    fail("is " + std::to_string(size) +
         " bytes, over max_file_bytes = " + std::to_string(max_bytes));
  }
  note_input_file(path);
  return size;
}

std::string read_bounded_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                              const std::string& error_file, const std::string& location,
                              std::string_view what) {
  const auto fail = [&](const std::string& message) -> void {
    throw SceneError(error_file, location, std::string(what) + " " + message);
  };
  const std::uintmax_t size = check_bounded_file(path, max_bytes, error_file, location, what);

  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot be opened for reading");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) fail("could not be read completely");
  return bytes;
}

}  // namespace cgw::scene_io
