#include "report/profile_plot.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/file_guard.h"

namespace cgw {

namespace {
constexpr int kPlotWidth = 640, kPlotHeight = 260, kMargin = 40, kLegendWidth = 240;
const char* const kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e",
                                "#9467bd", "#8c564b", "#17becf", "#7f7f7f"};
}  // namespace

ProfileLine row_profile(const std::string& label, const Image8& image, int row) {
  ProfileLine line{label, {}};
  for (int i = 0; i < image.width; ++i) {
    const Rgb8& p = image.at(i, row);
    line.values.push_back(0.299 * p.r + 0.587 * p.g + 0.114 * p.b);
  }
  return line;
}

void write_profile_csv(const std::filesystem::path& path, const std::vector<ProfileLine>& lines) {
  std::ofstream out = open_output_file(path);
  out << "column";
  for (const ProfileLine& l : lines) out << "," << l.label;
  out << "\n";
  const std::size_t n = lines.empty() ? 0 : lines.front().values.size();
  for (std::size_t i = 0; i < n; ++i) {
    out << i;
    for (const ProfileLine& l : lines) out << "," << l.values[i];
    out << "\n";
  }
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

void write_profile_svg(const std::filesystem::path& path, const std::string& title,
                       const std::vector<ProfileLine>& lines) {
  std::ofstream out = open_output_file(path);
  const std::size_t n = lines.empty() ? 0 : lines.front().values.size();
  const double x_scale = n > 1 ? double(kPlotWidth) / double(n - 1) : 1.0;
  const double y_scale = double(kPlotHeight) / 255.0;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='"
      << kPlotWidth + 2 * kMargin + kLegendWidth << "' height='" << kPlotHeight + 2 * kMargin
      << "' font-family='sans-serif' font-size='12'>\n";
  out << "<rect width='100%' height='100%' fill='white'/>\n";
  out << "<text x='" << kMargin << "' y='20'>" << title << "</text>\n";
  out << "<rect x='" << kMargin << "' y='" << kMargin << "' width='" << kPlotWidth << "' height='"
      << kPlotHeight << "' fill='none' stroke='#444'/>\n";
  for (int v = 0; v <= 255; v += 64) {
    const double y = kMargin + kPlotHeight - v * y_scale;
    out << "<text x='4' y='" << y + 4 << "'>" << v << "</text>\n";
  }
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::ostringstream points;
    for (std::size_t i = 0; i < n; ++i) {
      points << kMargin + double(i) * x_scale << ","
             << kMargin + kPlotHeight - lines[k].values[i] * y_scale << " ";
    }
    const char* colour = kColours[k % std::size(kColours)];
    out << "<polyline points='" << points.str() << "' fill='none' stroke='" << colour
        << "' stroke-width='1.5'/>\n";
    const int ly = kMargin + 16 * int(k) + 10;
    out << "<line x1='" << kMargin + kPlotWidth + 12 << "' y1='" << ly << "' x2='"
        << kMargin + kPlotWidth + 32 << "' y2='" << ly << "' stroke='" << colour
        << "' stroke-width='2'/>\n";
    out << "<text x='" << kMargin + kPlotWidth + 38 << "' y='" << ly + 4 << "'>" << lines[k].label
        << "</text>\n";
  }
  out << "<text x='" << kMargin << "' y='" << kPlotHeight + kMargin + 16
      << "'>column (pixels); luma Y' of the sRGB values</text>\n";
  out << "</svg>\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

}  // namespace cgw
