#include "gui/summary_table.h"

#include <imgui.h>

#include <algorithm>
#include <string_view>

#include "measure/counter_descriptions.h"
#include "report/format.h"

namespace cgw::gui {
namespace {

constexpr ImU32 kBestCell = IM_COL32(40, 120, 40, 255);
constexpr std::string_view kLabelSeparator = " / ";  // between the stages of pane_label()

std::vector<std::string> label_parts(const std::string& label) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = label.find(kLabelSeparator, start);
    parts.push_back(label.substr(start, at - start));
    if (at == std::string::npos) return parts;
    start = at + kLabelSeparator.size();
  }
}

std::string cell_text(const std::string& row, double value) {
  return row == "time (ms, median)" ? format_ms(value) : format_value(value);
}

// Measures where more is better (the texture family's PSNR and SSIM against its truth).
bool higher_is_better(const std::string& row) {
  const auto ends_with = [&](std::string_view suffix) {
    return row.size() >= suffix.size() &&
           row.compare(row.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends_with("psnr_db") || ends_with("ssim");
}

}  // namespace

std::vector<bool> lowest_values(const std::vector<std::optional<double>>& values) {
  std::vector<bool> best(values.size(), false);
  std::vector<double> present;
  for (const auto& v : values) {
    if (v) present.push_back(*v);
  }
  if (present.size() < 2) return best;
  const auto [low, high] = std::minmax_element(present.begin(), present.end());
  if (*low == *high) return best;
  for (std::size_t k = 0; k < values.size(); ++k) best[k] = values[k] && *values[k] == *low;
  return best;
}

std::vector<SummaryRow> summary_rows(const std::vector<const PaneOutput*>& panes,
                                     ImageMeasure measure) {
  std::vector<SummaryRow> rows;
  const auto add = [&](const std::string& name, auto value_of) {
    SummaryRow row{name, {}, {}};
    for (const PaneOutput* p : panes) {
      row.values.push_back(p != nullptr && p->failure.empty() ? value_of(*p) : std::nullopt);
    }
    if (higher_is_better(name)) {
      std::vector<std::optional<double>> negated;
      for (const auto& v : row.values)
        negated.push_back(v ? std::optional<double>(-*v) : std::nullopt);
      row.best = lowest_values(negated);
    } else {
      row.best = lowest_values(row.values);
    }
    rows.push_back(std::move(row));
  };
  add("time (ms, median)",
      [](const PaneOutput& p) { return std::optional<double>(p.time.median_ms); });
  // Texture and shading panes measure an image error: they are ranked by the measure chosen
  // (RMSE by default), the plot's axis too. What they count is pixels more than one 8-bit step
  // off: shown, but not marked best, since it favours the sharpest filter (visibility panes: ids
  // that differ, their error).
  const std::string ranked(measure_counter(measure));
  const bool image_error = std::any_of(panes.begin(), panes.end(), [&](const PaneOutput* p) {
    return p != nullptr && p->failure.empty() && p->counters.has(ranked);
  });
  if (image_error) {
    add(ranked, [&](const PaneOutput& p) {
      return p.counters.has(ranked) ? std::optional<double>(p.counters.get(ranked)) : std::nullopt;
    });
  }
  add(image_error ? "pixels beyond one step" : "pixels differing",
      [](const PaneOutput& p) { return std::optional<double>(double(p.pixels_differing)); });
  if (image_error) rows.back().best.assign(panes.size(), false);
  std::vector<std::string> names;  // every pane's counters, in first-seen order
  for (const PaneOutput* p : panes) {
    if (p == nullptr) continue;
    for (const Counter& c : p->counters.all()) {
      if (std::find(names.begin(), names.end(), c.name) == names.end()) names.push_back(c.name);
    }
  }
  for (const std::string& name : names) {
    if (image_error && name == ranked) continue;  // shown above
    add(name, [&](const PaneOutput& p) {
      return p.counters.has(name) ? std::optional<double>(p.counters.get(name)) : std::nullopt;
    });
  }
  return rows;
}

std::string measure_help(const std::string& row) {
  if (row == "time (ms, median)") {
    return "the pane's own stage, median of its timed runs, in ms (shading panes: the shadow "
           "and transparency stages' work once per frame added)";
  }
  if (row == "pixels differing") return "pixels whose polygon id differs from the reference's";
  if (row == "pixels beyond one step") {
    return "pixels more than one 8-bit step (1/255, sRGB-encoded) from the reference's colour";
  }
  const CounterDescription* d = describe_counter(row);
  return d ? counter_help_text(*d) : std::string();
}

void measure_tooltip(const std::string& row) {
  if (!ImGui::IsItemHovered()) return;
  const std::string help = measure_help(row);
  if (!help.empty()) ImGui::SetTooltip("%s", help.c_str());
}

std::vector<std::string> distinguishing_labels(const std::vector<const PaneOutput*>& panes) {
  std::vector<std::vector<std::string>> parts;
  for (const PaneOutput* p : panes) {
    if (p != nullptr) parts.push_back(label_parts(p->label));
  }
  const auto shared = [&](const std::string& part) {
    return parts.size() > 1 &&
           std::all_of(parts.begin(), parts.end(), [&](const std::vector<std::string>& others) {
             return std::find(others.begin() + 1, others.end(), part) != others.end();
           });
  };
  std::vector<std::string> out;
  for (const PaneOutput* p : panes) {
    if (p == nullptr) {
      out.push_back("-");
      continue;
    }
    const std::vector<std::string> own = label_parts(p->label);
    std::string label = own.front();
    for (std::size_t k = 1; k < own.size(); ++k) {
      if (!shared(own[k])) label += std::string(kLabelSeparator) + own[k];
    }
    out.push_back(short_label(label));
  }
  return out;
}

void draw_summary_table(const std::vector<const PaneOutput*>& panes, ImageMeasure measure) {
  const std::vector<SummaryRow> rows = summary_rows(panes, measure);
  const std::vector<std::string> labels = distinguishing_labels(panes);
  const int columns = static_cast<int>(panes.size()) + 1;
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollX | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("summary", columns, flags)) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  ImGui::TableSetupColumn("measure (best: green)");
  for (std::size_t k = 0; k < panes.size(); ++k) {
    const std::string title = std::to_string(k + 1) + ": " + labels[k];
    ImGui::TableSetupColumn((title + "##" + std::to_string(k)).c_str());
  }
  ImGui::TableHeadersRow();
  for (const SummaryRow& row : rows) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const bool ranked_row = row.name == measure_counter(measure);
    ImGui::TextUnformatted(
        (short_counter_name(row.name) + (ranked_row ? " (ranked by)" : "")).c_str());
    measure_tooltip(row.name);
    for (std::size_t k = 0; k < row.values.size(); ++k) {
      ImGui::TableNextColumn();
      if (row.best[k]) ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, kBestCell);
      ImGui::TextUnformatted(row.values[k] ? cell_text(row.name, *row.values[k]).c_str() : "-");
    }
  }
  ImGui::EndTable();
}

}  // namespace cgw::gui
