#include "report/texture_scale_report.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "io/file_guard.h"

namespace cgw {
namespace {

constexpr double kTrilinearTarget = 1.0;  // ours / llvmpipe trilinear
constexpr double kAnisoTarget = 2.0;      // ours / llvmpipe anisotropic
constexpr double kOiioTarget = 10.0;      // ours / OIIO's matching mode

const ScaleRow* find_row(const ScaleRun& run, const std::string& label) {
  for (const ScaleRow& r : run.rows) {
    if (r.label == label) return &r;
  }
  return nullptr;
}

double ratio(const ScaleMeasure& ours, const ScaleMeasure& theirs) {
  return ours.ran && theirs.ran && theirs.rate() > 0 ? ours.rate() / theirs.rate() : 0.0;
}

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

// The rate ratio of each round (ours and theirs timed in the same round), lowest and highest:
// how far the shared machine moved it. Empty unless both have a frame in every round.
std::optional<std::pair<double, double>> round_ratio_range(const ScaleMeasure& ours,
                                                           const ScaleMeasure& theirs) {
  if (!ours.ran || !theirs.ran || ours.frame_ms.empty() ||
      ours.frame_ms.size() != theirs.frame_ms.size() || ours.samples <= 0 || theirs.samples <= 0) {
    return std::nullopt;
  }
  std::pair<double, double> range{std::numeric_limits<double>::infinity(), 0.0};
  for (std::size_t r = 0; r < ours.frame_ms.size(); ++r) {
    if (ours.frame_ms[r] <= 0 || theirs.frame_ms[r] <= 0) return std::nullopt;
    const double q = (ours.samples / ours.frame_ms[r]) / (theirs.samples / theirs.frame_ms[r]);
    range = {std::min(range.first, q), std::max(range.second, q)};
  }
  return range;
}

std::string per_round(const ScaleMeasure& ours, const ScaleMeasure& theirs) {
  const auto range = round_ratio_range(ours, theirs);
  if (!range) return "";
  return " (per round " + fixed(range->first, 2) + "-" + fixed(range->second, 2) + "x)";
}

std::string mega(double rate) { return fixed(rate / 1e6, rate < 1e6 ? 3 : 2); }

// Table cells, right-aligned; "-" where the implementation did not run.
std::string rate_cell(const ScaleMeasure& m, int width) {
  std::ostringstream s;
  s << std::setw(width) << (m.ran ? mega(m.rate()) : "-");
  return s.str();
}
std::string ratio_cell(double q) {
  std::ostringstream s;
  s << std::setw(9) << (q > 0 ? fixed(q, 2) : "-");
  return s.str();
}
std::string rmse_cell(const ScaleMeasure& m, int width) {
  std::ostringstream s;
  s << std::setw(width) << (m.ran ? fixed(m.error.rmse, 4) : "-");
  return s.str();
}

nlohmann::ordered_json measure_json(const ScaleMeasure& m) {
  nlohmann::ordered_json j;
  j["ran"] = m.ran;
  if (!m.mode.empty()) j["mode"] = m.mode;
  if (!m.note.empty()) j["note"] = m.note;
  if (!m.ran) return j;
  j["median_ms"] = m.median_ms();
  j["repeat"] = m.frame_ms.size();
  j["frame_ms"] = m.frame_ms;
  j["samples"] = m.samples;
  j["samples_per_s"] = m.rate();
  j["rmse"] = m.error.rmse;
  j["error_pixels"] = m.error.pixels;
  return j;
}

}  // namespace

std::vector<ScaleTarget> scale_targets(const ScaleRun& run) {
  std::vector<ScaleTarget> out;
  {
    ScaleTarget t{"trilinear >= llvmpipe's trilinear rate", std::nullopt,
                  "not measured in this run"};
    const ScaleRow* r = find_row(run, "trilinear");
    if (r != nullptr && r->ours.ran && r->llvmpipe.ran) {
      const double q = ratio(r->ours, r->llvmpipe);
      t.met = q >= kTrilinearTarget;
      t.detail = "ours " + mega(r->ours.rate()) + " vs llvmpipe " + mega(r->llvmpipe.rate()) +
                 " Msamples/s: " + fixed(q, 2) + "x" + per_round(r->ours, r->llvmpipe);
    }
    out.push_back(t);
  }
  {
    ScaleTarget t{"aniso >= 2x llvmpipe's anisotropic rate at no more RMSE", std::nullopt,
                  "not measured in this run"};
    const ScaleRow* r = find_row(run, "aniso");
    if (r != nullptr && r->ours.ran && r->llvmpipe.ran) {
      const double q = ratio(r->ours, r->llvmpipe);
      const ImageError ours_error = r->ours_on_llvmpipe_rows.value_or(r->ours.error);
      const bool fast = q >= kAnisoTarget, accurate = ours_error.rmse <= r->llvmpipe.error.rmse;
      t.met = fast && accurate;
      t.detail = "ours " + mega(r->ours.rate()) + " vs llvmpipe " + mega(r->llvmpipe.rate()) +
                 " Msamples/s: " + fixed(q, 2) + "x" + per_round(r->ours, r->llvmpipe) + " (" +
                 (fast ? "met" : "not met") + "); RMSE ours " + fixed(ours_error.rmse, 4) +
                 " vs llvmpipe " + fixed(r->llvmpipe.error.rmse, 4) +
                 (r->ours_on_llvmpipe_rows ? " on the rows llvmpipe drew" : "") + " (" +
                 (accurate ? "met" : "not met") + ")";
    }
    out.push_back(t);
  }
  {
    ScaleTarget t{"every filter >= 10x OIIO's matching mode", std::nullopt,
                  "not measured in this run"};
    std::vector<std::string> failed, stand_ins;
    double worst = 0.0;
    std::string worst_label;
    int compared = 0;
    for (const ScaleRow& r : run.rows) {
      if (!r.ours.ran || !r.oiio.ran) continue;
      const double q = ratio(r.ours, r.oiio);
      if (!r.oiio_matching) {
        stand_ins.push_back(r.label + " " + fixed(q, 1) + "x");
        continue;
      }
      ++compared;
      if (worst_label.empty() || q < worst) {
        worst = q;
        worst_label = r.label;
      }
      if (q < kOiioTarget) failed.push_back(r.label + " " + fixed(q, 1) + "x");
    }
    if (compared > 0) {
      t.met = failed.empty();
      t.detail = std::to_string(compared - static_cast<int>(failed.size())) + " of " +
                 std::to_string(compared) + " filters with a matching mode; lowest " + worst_label +
                 " " + fixed(worst, 1) + "x";
      for (const std::string& f : failed) t.detail += "; below: " + f;
      if (!stand_ins.empty()) {
        t.detail += " (no matching mode, against OIIO's aniso:";
        for (const std::string& s : stand_ins) t.detail += " " + s;
        t.detail += ")";
      }
    }
    out.push_back(t);
  }
  return out;
}

void print_scale_table(std::ostream& out, const ScaleRun& run) {
  out << run.scene << ": " << run.texture_width << "x" << run.texture_height << " texture at "
      << run.width << "x" << run.height << ", truth " << run.truth_label << " ("
      << fixed(run.truth_ms / 1000.0, 1) << " s); ours and OIIO " << run.threads
      << " thread(s), ours " << run.lanes << " lanes, llvmpipe " << run.llvmpipe_threads
      << " (LP_NUM_THREADS); Msamples/s from medians\n";
  out << std::left << std::setw(22) << "filter" << std::right << std::setw(9) << "ours"
      << std::setw(10) << "llvmpipe" << std::setw(9) << "OIIO" << std::setw(9) << "/llvm"
      << std::setw(9) << "/OIIO" << std::setw(10) << "RMSE" << std::setw(10) << "llvmpipe"
      << std::setw(9) << "OIIO" << std::setw(9) << "fetches"
      << "  OIIO mode\n";
  std::vector<std::string> notes;
  for (const ScaleRow& r : run.rows) {
    const bool sampled_rows =
        r.llvmpipe.ran && !r.llvmpipe.note.empty();  // marked *, explained below
    out << std::left << std::setw(22) << r.label << std::right << rate_cell(r.ours, 9)
        << rate_cell(r.llvmpipe, 9) << (sampled_rows ? "*" : " ") << rate_cell(r.oiio, 9)
        << ratio_cell(ratio(r.ours, r.llvmpipe)) << ratio_cell(ratio(r.ours, r.oiio))
        << rmse_cell(r.ours, 10) << rmse_cell(r.llvmpipe, 10) << rmse_cell(r.oiio, 9)
        << std::setw(9) << fixed(r.fetches_per_sample, 1) << "  "
        << (r.oiio.ran ? r.oiio.mode + (r.oiio_matching ? "" : " (stand-in)") : "-") << "\n";
    if (sampled_rows) {
      std::string note = "* llvmpipe " + r.label + ": " + r.llvmpipe.note;
      if (r.ours_on_llvmpipe_rows)
        note += "; ours on those rows: RMSE " + fixed(r.ours_on_llvmpipe_rows->rmse, 4);
      notes.push_back(note);
    }
  }
  for (const std::string& n : notes) out << n << "\n";
}

void print_scale_targets(std::ostream& out, const std::vector<ScaleTarget>& targets) {
  for (const ScaleTarget& t : targets) {
    out << "target: " << t.name << ": "
        << (!t.met   ? "not measured"
            : *t.met ? "met"
                     : "NOT met")
        << " - " << t.detail << "\n";
  }
}

nlohmann::ordered_json scale_json(const ScaleRun& run, const std::vector<ScaleTarget>& targets) {
  nlohmann::ordered_json doc;
  doc["family"] = "texture";
  doc["section"] = "scale";
  doc["scene"] = run.scene;
  doc["width"] = run.width;
  doc["height"] = run.height;
  doc["texture"] = {run.texture_width, run.texture_height};
  doc["truth"] = {
      {"label", run.truth_label}, {"supersample_per_axis", run.supersample}, {"ms", run.truth_ms}};
  doc["threads"] = {
      {"ours", run.threads}, {"oiio", run.threads}, {"llvmpipe", run.llvmpipe_threads}};
  doc["ours_lanes"] = run.lanes;
  doc["renderer"] = run.renderer;
  doc["rows"] = nlohmann::ordered_json::array();
  for (const ScaleRow& r : run.rows) {
    nlohmann::ordered_json j;
    j["filter"] = r.label;
    j["texel_fetches_per_sample"] = r.fetches_per_sample;
    j["ours"] = measure_json(r.ours);
    j["llvmpipe"] = measure_json(r.llvmpipe);
    j["oiio"] = measure_json(r.oiio);
    j["oiio"]["matching_mode"] = r.oiio_matching;
    j["ours_over_llvmpipe"] = ratio(r.ours, r.llvmpipe);
    j["ours_over_oiio"] = ratio(r.ours, r.oiio);
    if (r.ours_on_llvmpipe_rows) j["ours_rmse_on_llvmpipe_rows"] = r.ours_on_llvmpipe_rows->rmse;
    doc["rows"].push_back(j);
  }
  doc["targets"] = nlohmann::ordered_json::array();
  for (const ScaleTarget& t : targets) {
    doc["targets"].push_back(
        {{"target", t.name},
         {"met", t.met ? nlohmann::ordered_json(*t.met) : nlohmann::ordered_json(nullptr)},
         {"detail", t.detail}});
  }
  return doc;
}

void write_scale_csv(const std::filesystem::path& path, const ScaleRun& run) {
  std::ofstream out = open_output_file(path);
  out << "filter,ours_samples_per_s,llvmpipe_samples_per_s,oiio_samples_per_s,ours_over_llvmpipe,"
         "ours_over_oiio,"
         "ours_rmse,llvmpipe_rmse,oiio_rmse,ours_median_ms,llvmpipe_median_ms,oiio_median_ms,"
         "texel_fetches_per_sample,oiio_mode,llvmpipe_note\n";
  const auto num = [](const ScaleMeasure& m, double v) {
    return m.ran ? std::to_string(v) : std::string();
  };
  for (const ScaleRow& r : run.rows) {
    out << r.label << "," << num(r.ours, r.ours.rate()) << "," << num(r.llvmpipe, r.llvmpipe.rate())
        << "," << num(r.oiio, r.oiio.rate()) << "," << ratio(r.ours, r.llvmpipe) << ","
        << ratio(r.ours, r.oiio) << "," << num(r.ours, r.ours.error.rmse) << ","
        << num(r.llvmpipe, r.llvmpipe.error.rmse) << "," << num(r.oiio, r.oiio.error.rmse) << ","
        << num(r.ours, r.ours.median_ms()) << "," << num(r.llvmpipe, r.llvmpipe.median_ms()) << ","
        << num(r.oiio, r.oiio.median_ms()) << "," << r.fetches_per_sample << ","
        << (r.oiio.ran ? r.oiio.mode : "") << ",\"" << r.llvmpipe.note << "\"\n";
  }
  if (!out) throw std::runtime_error(path.string() + ": cannot write file");
}

}  // namespace cgw
