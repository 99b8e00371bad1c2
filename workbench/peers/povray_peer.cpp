#include "peers/povray_peer.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/image_io.h"

namespace cgw::peers {

namespace {
std::string shell_quoted(const std::filesystem::path& p) {
  std::string out = "'";
  for (char c : p.string()) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The whole number after `label` (spaces between), 0 when the label is not there.
std::uint64_t count_after(const std::string& log, const std::string& label) {
  const std::size_t at = log.find(label);
  if (at == std::string::npos) return 0;
  std::size_t k = at + label.size();
  while (k < log.size() && log[k] == ' ') ++k;
  std::uint64_t n = 0;
  for (; k < log.size() && log[k] >= '0' && log[k] <= '9'; ++k)
    n = 10 * n + std::uint64_t(log[k] - '0');
  return n;
}

// "Trace Time:  0 hours  0 minutes  0 seconds (0.034 seconds)": the number in the brackets.
double trace_seconds_of(const std::string& log) {
  const std::size_t at = log.find("Trace Time:");
  if (at == std::string::npos) return 0.0;
  const std::size_t open = log.find('(', at), end = log.find('\n', at);
  if (open == std::string::npos || open > end) return 0.0;
  return std::strtod(log.c_str() + open + 1, nullptr);
}

std::string last_lines(const std::string& text, int n) {
  std::size_t at = text.size();
  for (int k = 0; k < n && at > 0; ++k) at = text.rfind('\n', at - 1);
  return at == std::string::npos ? text : text.substr(at + 1);
}
}  // namespace

std::string find_povray() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path exe = std::filesystem::path(dir) / "povray";
    std::error_code ec;
    if (std::filesystem::is_regular_file(exe, ec)) return exe.string();
  }
  return {};
}

PovRun run_povray(const std::filesystem::path& pov_file, const std::filesystem::path& png_file,
                  int width, int height, int threads) {
  const std::string exe = find_povray();
  if (exe.empty())
    throw std::runtime_error(
        "povray is not installed (Debian package povray; ./bootstrap.sh "
        "installs it)");
  const std::filesystem::path log_file =
      png_file.parent_path() / (png_file.stem().string() + ".log");
  // -D: no display; -A: no anti-aliasing; +WT: threads; File_Gamma=sRGB: the encoding ours uses.
  // POV-Ray reads its configuration from HOME, which may be unset or unwritable: point it away.
  const std::string command = "HOME=/nonexistent " + shell_quoted(exe) + " -D -A +FN +W" +
                              std::to_string(width) + " +H" + std::to_string(height) + " +WT" +
                              std::to_string(threads) + " File_Gamma=sRGB +I" +
                              shell_quoted(pov_file) + " +O" + shell_quoted(png_file) + " > " +
                              shell_quoted(log_file) + " 2>&1";
  const int status = std::system(command.c_str());
  PovRun run;
  {
    std::ifstream in(log_file);
    std::stringstream text;
    text << in.rdbuf();
    run.log = text.str();
  }
  if (status != 0 || !std::filesystem::exists(png_file)) {
    throw std::runtime_error("povray failed on " + pov_file.string() + ":\n" +
                             last_lines(run.log, 8));
  }
  run.image = read_png(png_file);
  run.rays = count_after(run.log, "Rays:");
  run.shadow_rays = count_after(run.log, "Shadow Ray Tests:");
  run.reflected = count_after(run.log, "Reflected Rays:");
  run.refracted = count_after(run.log, "Refracted Rays:");
  run.trace_seconds = trace_seconds_of(run.log);
  return run;
}

}  // namespace cgw::peers
