#include "io/file_guard.h"

#include <mutex>
#include <set>
#include <system_error>

#include "common/options.h"

namespace cgw {
namespace {

std::mutex& guard_mutex() {
  static std::mutex m;
  return m;
}

std::set<std::filesystem::path>& inputs() {
  static std::set<std::filesystem::path> paths;
  return paths;
}

// Links, "." and ".." resolved as far as the path exists (weakly_canonical); an output that does
// not exist yet keeps its name after its resolved folder, so it can equal no input.
std::filesystem::path comparable(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::path p = std::filesystem::weakly_canonical(path, error);
  return error ? std::filesystem::absolute(path, error).lexically_normal() : p;
}

}  // namespace

void note_input_file(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return;
  const std::filesystem::path key = comparable(path);
  const std::lock_guard<std::mutex> lock(guard_mutex());
  inputs().insert(key);
}

void check_output_path(const std::filesystem::path& output) {
  const std::filesystem::path key = comparable(output);
  const std::lock_guard<std::mutex> lock(guard_mutex());
  if (inputs().count(key) > 0) {
    throw UsageError(output.string() + " is an input of this command (" + key.string() +
                     "); refusing to overwrite it: choose another output path");
  }
}

std::ofstream open_output_file(const std::filesystem::path& output) {
  check_output_path(output);
  return std::ofstream(output);
}

}  // namespace cgw
