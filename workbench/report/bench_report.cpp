#include "report/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>

#include "io/file_guard.h"
#include "report/format.h"

namespace cgw {
namespace {

// Errors of 0 are drawn on the plot's floor, labelled "exact".
constexpr double kErrorFloor = 1e-7;
constexpr int kPlotWidth = 760, kPlotHeight = 480, kPlotMargin = 60;

const char* const kPalette[] = {"#e6194b", "#3cb44b", "#4363d8", "#f58231", "#911eb4",
                                "#42d4f4", "#f032e6", "#9a6324", "#808000", "#000075"};

}  // namespace

std::map<std::string, double> fit_time_exponents(const std::vector<BenchRow>& rows,
                                                 const std::string& series,
                                                 std::size_t min_triangles) {
  std::map<std::string, std::vector<std::pair<double, double>>> points;
  for (const BenchRow& r : rows) {
    if (r.ran && r.series == series && r.triangles >= min_triangles && r.time.median_ms > 0.0) {
      points[r.label].push_back(
          {std::log(static_cast<double>(r.triangles)), std::log(r.time.median_ms)});
    }
  }
  std::map<std::string, double> out;
  for (const auto& [label, p] : points) {
    if (p.size() < 2) continue;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [x, y] : p) sx += x, sy += y, sxx += x * x, sxy += x * y;
    const double n = static_cast<double>(p.size());
    const double denominator = n * sxx - sx * sx;
    if (denominator > 0.0) out[label] = (n * sxy - sx * sy) / denominator;
  }
  return out;
}

nlohmann::ordered_json bench_json(const std::vector<BenchRow>& rows) {
  nlohmann::ordered_json doc;
  doc["format_version"] = 1;
  doc["rows"] = nlohmann::ordered_json::array();
  std::set<std::string> series;
  for (const BenchRow& r : rows) {
    nlohmann::ordered_json row{{"scene", r.scene}, {"series", r.series}, {"triangles", r.triangles},
                               {"width", r.width}, {"height", r.height}, {"algorithm", r.label},
                               {"ran", r.ran}};
    if (!r.ran) {
      row["skipped"] = r.skipped;
    } else {
      row["pipeline_ms"] = r.pipeline_ms;
      row["time_ms"] = {{"median", r.time.median_ms},
                        {"min", r.time.min_ms},
                        {"max", r.time.max_ms},
                        {"repeat", r.time.repeat}};
      row["counters"] = nlohmann::ordered_json::object();
      for (const Counter& c : r.counters.all()) row["counters"][c.name] = c.value;
      row["error"] = {{"reference", r.reference},
                      {"pixels_differing", r.pixels_differing},
                      {"fraction", r.fraction}};
    }
    doc["rows"].push_back(std::move(row));
    if (r.series != "file") series.insert(r.series);
  }
  doc["time_exponents"] = nlohmann::ordered_json::object();
  for (const std::string& s : series) {
    for (const auto& [label, b] : fit_time_exponents(rows, s, 1000))
      doc["time_exponents"][s][label] = b;
  }
  return doc;
}

void write_bench_csv(const std::filesystem::path& path, const std::vector<BenchRow>& rows) {
  std::ofstream out = open_output_file(path);
  out << "scene,series,triangles,width,height,algorithm,ran,median_ms,min_ms,max_ms,repeat,"
         "fragments,pixels_differing,fraction,reference,skipped\n";
  for (const BenchRow& r : rows) {
    out << r.scene << "," << r.series << "," << r.triangles << "," << r.width << "," << r.height
        << "," << r.label << "," << (r.ran ? 1 : 0) << "," << r.time.median_ms << ","
        << r.time.min_ms << "," << r.time.max_ms << "," << r.time.repeat << ","
        << format_value(r.counters.get("visibility/fragments")) << "," << r.pixels_differing << ","
        << r.fraction << "," << r.reference << ",\"" << r.skipped << "\"\n";
  }
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

void write_bench_svg(const std::filesystem::path& path, const std::vector<BenchRow>& rows,
                     const std::string& error_caption) {
  double t_lo = 1e300, t_hi = 0;
  std::vector<std::string> labels;
  for (const BenchRow& r : rows) {
    if (!r.ran) continue;
    t_lo = std::min(t_lo, std::max(r.time.median_ms, 1e-3));
    t_hi = std::max(t_hi, std::max(r.time.median_ms, 1e-3));
    if (std::find(labels.begin(), labels.end(), r.label) == labels.end()) labels.push_back(r.label);
  }
  if (t_hi <= 0) t_lo = 1e-3, t_hi = 1;
  const double lx0 = std::floor(std::log10(t_lo)),
               lx1 = std::max(lx0 + 1, std::ceil(std::log10(t_hi)));
  const double ly0 = std::log10(kErrorFloor), ly1 = 0.0;
  const int pw = kPlotWidth - 2 * kPlotMargin, ph = kPlotHeight - 2 * kPlotMargin;
  auto px = [&](double ms) {
    return kPlotMargin + (std::log10(std::max(ms, 1e-3)) - lx0) / (lx1 - lx0) * pw;
  };
  auto py = [&](double e) {
    return kPlotMargin + ph - (std::log10(std::max(e, kErrorFloor)) - ly0) / (ly1 - ly0) * ph;
  };
  std::ofstream out = open_output_file(path);
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kPlotWidth + 220 << "' height='"
      << kPlotHeight << "' font-family='sans-serif' font-size='11'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << kPlotMargin << "' y='20' font-size='14'>time against error (log-log; "
      << error_caption << ")</text>\n";
  for (double d = lx0; d <= lx1; d += 1) {
    const double x = px(std::pow(10.0, d));
    out << "<line x1='" << x << "' y1='" << kPlotMargin << "' x2='" << x << "' y2='"
        << kPlotMargin + ph << "' stroke='#ddd'/><text x='" << x - 12 << "' y='"
        << kPlotMargin + ph + 16 << "'>1e" << d << " ms</text>\n";
  }
  for (double d = ly0; d <= ly1; d += 1) {
    const double y = py(std::pow(10.0, d));
    out << "<line x1='" << kPlotMargin << "' y1='" << y << "' x2='" << kPlotMargin + pw << "' y2='"
        << y << "' stroke='#ddd'/><text x='4' y='" << y + 4 << "'>"
        << (d == ly0 ? std::string("exact") : "1e" + format_value(d)) << "</text>\n";
  }
  // The Pareto front of each scene: no other result there is both faster and more accurate.
  std::set<std::string> scenes;
  for (const BenchRow& r : rows) scenes.insert(r.scene);
  for (const std::string& scene : scenes) {
    std::vector<const BenchRow*> pts;
    for (const BenchRow& r : rows) {
      if (r.ran && r.scene == scene) pts.push_back(&r);
    }
    std::sort(pts.begin(), pts.end(), [](const BenchRow* a, const BenchRow* b) {
      return a->time.median_ms < b->time.median_ms;
    });
    std::string poly;
    double best = 2.0;
    for (const BenchRow* r : pts) {
      if (r->fraction < best) {
        best = r->fraction;
        poly += std::to_string(px(r->time.median_ms)) + "," + std::to_string(py(r->fraction)) + " ";
      }
    }
    out << "<polyline points='" << poly << "' fill='none' stroke='#999' stroke-dasharray='3,2'/>\n";
  }
  for (const BenchRow& r : rows) {
    if (!r.ran) continue;
    const auto k =
        static_cast<std::size_t>(std::find(labels.begin(), labels.end(), r.label) - labels.begin());
    out << "<circle cx='" << px(r.time.median_ms) << "' cy='" << py(r.fraction) << "' r='4' fill='"
        << kPalette[k % std::size(kPalette)] << "'><title>" << r.label << " on " << r.scene << ": "
        << r.time.median_ms << " ms, " << r.pixels_differing << " px</title></circle>\n";
  }
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const int y = kPlotMargin + 16 * static_cast<int>(k);
    out << "<circle cx='" << kPlotWidth + 10 << "' cy='" << y << "' r='4' fill='"
        << kPalette[k % std::size(kPalette)] << "'/><text x='" << kPlotWidth + 20 << "' y='"
        << y + 4 << "'>" << labels[k] << "</text>\n";
  }
  out << "</svg>\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

void print_bench_table(std::ostream& out, const std::vector<BenchRow>& rows) {
  char line[512];
  std::snprintf(line, sizeof line, "%-26s %9s %-30s %11s %11s %14s %12s\n", "scene", "triangles",
                "algorithm", "median ms", "Mfrag/s", "px differing", "vs");
  out << line;
  for (const BenchRow& r : rows) {
    if (!r.ran) {
      std::snprintf(line, sizeof line, "%-26s %9zu %-30s   skipped: %s\n", r.scene.c_str(),
                    r.triangles, r.label.c_str(), r.skipped.c_str());
    } else {
      const double frags = r.counters.get("visibility/fragments");
      const std::string rate = frags > 0 && r.time.median_ms > 0
                                   ? format_value(std::round(frags / r.time.median_ms / 1e1) / 1e2)
                                   : "-";
      std::snprintf(line, sizeof line, "%-26s %9zu %-30s %11s %11s %14llu %12s\n", r.scene.c_str(),
                    r.triangles, r.label.c_str(), format_ms(r.time.median_ms).c_str(), rate.c_str(),
                    static_cast<unsigned long long>(r.pixels_differing), r.reference.c_str());
    }
    out << line;
  }
}

}  // namespace cgw
