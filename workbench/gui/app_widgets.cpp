// The widgets of WorkbenchApp's frame: toolbar, panes, summary and plot (app.cpp holds its state
// and the runs).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "color/channel_image.h"
#include "gui/app.h"
#include "gui/camera_control.h"
#include "gui/summary_table.h"
#include "report/colour_report.h"
#include "report/format.h"
#include "report/text_renderer.h"
#include "scene/scene_loader.h"

namespace cgw::gui {
namespace {

constexpr double kOrbitRadiansPerPixel = 0.01;
constexpr double kDollyPerWheelStep = 0.1;
constexpr float kPlotShare = 0.5f;  // of the bottom row's width
constexpr int kMaxRepeatInWindow = 9;
constexpr float kSceneComboWidth = 220.0f;
constexpr float kFamilyComboWidth = 90.0f;
constexpr float kMinCountersHeight = 90.0f;
constexpr float kMinFieldWidth = 40.0f;
constexpr float kMinScale = 0.05f;  // a very narrow pane still has an image to hover
constexpr float kControlRows =
    6.0f;  // heading, family, two of stages, views, layer; and the options' rows
constexpr std::size_t kMinOptionRows = 1;
constexpr float kLightEditorWidth = 380.0f;
constexpr float kLightEditorHeight = 520.0f;
constexpr float kLightEditorMargin = 12.0f;
constexpr float kPositionSpeed = 0.05f;  // world units per pixel dragged
constexpr float kDirectionSpeed = 0.01f;
constexpr float kAttenuationSpeed = 0.005f;
constexpr float kAngleSpeed = 0.2f;  // degrees per pixel dragged
constexpr double kMaxSpotCutoff = 90.0;
constexpr double kMaxSpotExponent = 128.0;
constexpr LightKind kLightKinds[] = {LightKind::point, LightKind::directional, LightKind::spot};
constexpr float kCounterNameWeight = 1.5f;  // names are longer than values
const int kMaxImageSide = SceneLimits{}.max_image_side;
const ImVec4 kPaneHeading{1.0f, 0.85f, 0.4f, 1.0f};
constexpr ImU32 kProbeMark = IM_COL32(255, 255, 255, 255);

bool combo(const char* label, const std::vector<std::string>& items, std::string& value,
           const std::vector<std::string>& tooltips = {}) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (std::size_t k = 0; k < items.size(); ++k) {
      const bool selected = items[k] == value;
      if (ImGui::Selectable(items[k].c_str(), selected) && !selected) {
        value = items[k];
        changed = true;
      }
      if (k < tooltips.size() && ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", tooltips[k].c_str());
    }
    ImGui::EndCombo();
  }
  return changed;
}

// The stages a pane has a combo box for, in the order a frame runs them. The cull stage is the
// visibility algorithm's `cull` option, as on the command line.
bool has_combo(Stage stage) { return stage != Stage::cull; }

// The chosen algorithm of `stage` in `recipe` among the stage's algorithms (null if none is).
const StageAlgorithm* chosen(const std::vector<StageAlgorithm>& algorithms, const Recipe& recipe,
                             Stage stage) {
  const Choice* choice = stage_choice(recipe, stage);
  const std::string name = choice != nullptr ? choice->name : recipe.get(stage);
  const auto it = std::find_if(algorithms.begin(), algorithms.end(),
                               [&](const StageAlgorithm& a) { return a.name == name; });
  return it == algorithms.end() ? nullptr : &*it;
}

// Rows of option fields a stage's chosen algorithm needs: two options a row.
std::size_t option_rows(const Recipe& recipe, Stage stage) {
  const std::vector<StageAlgorithm> algorithms = stage_algorithms(stage);
  const StageAlgorithm* a = chosen(algorithms, recipe, stage);
  return a == nullptr ? 0 : (a->options.size() + 1) / 2;
}

// The other stages' option rows (shown when the pane asks for them).
std::size_t other_option_rows(const Pane& pane) {
  std::size_t rows = 0;
  for (const StageDescription& d : frame_stages()) {
    if (has_combo(d.stage) && d.stage != pane.stage) rows += option_rows(pane.recipe, d.stage);
  }
  return rows;
}

// Rows of option fields a pane needs: its own stage's, then a line to show the other stages'
// options, and those when shown.
std::size_t option_rows(const Pane& pane) {
  const std::size_t others = other_option_rows(pane);
  return option_rows(pane.recipe, pane.stage) +
         (others > 0 ? 1 + (pane.other_options ? others : 0) : 0);
}

// A combo box of a stage's algorithms; true when the pane's recipe changed.
bool stage_combo(const char* id, Recipe& recipe, Stage stage, const std::string& prefix) {
  const std::vector<StageAlgorithm> algorithms = stage_algorithms(stage);
  std::vector<std::string> names, summaries;
  for (const StageAlgorithm& a : algorithms) {
    names.push_back(a.name + (a.is_reference ? " (reference)" : ""));
    summaries.push_back(a.summary);
  }
  const StageAlgorithm* entry = chosen(algorithms, recipe, stage);
  std::string shown =
      entry == nullptr ? recipe.get(stage) : names[std::size_t(entry - algorithms.data())];
  std::string preview = prefix + shown;
  bool changed = false;
  if (ImGui::BeginCombo(id, preview.c_str())) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      const bool selected = entry != nullptr && &algorithms[k] == entry;
      if (ImGui::Selectable(names[k].c_str(), selected) && !selected) {
        set_stage(recipe, stage, algorithms[k].name, {});
        changed = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", summaries[k].c_str());
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s: %s", describe(stage).name.c_str(), describe(stage).summary.c_str());
  }
  return changed;
}

}  // namespace

void WorkbenchApp::draw_toolbar() {
  std::string scene_name = scene_path_.filename().string();
  ImGui::SetNextItemWidth(kSceneComboWidth);
  if (ImGui::BeginCombo("scene", scene_name.c_str(), ImGuiComboFlags_HeightLarge)) {
    scene_files_ = list_scene_files(scenes_dir_);
    for (const auto& f : scene_files_) {
      if (ImGui::Selectable(f.filename().string().c_str(), f == scene_path_)) load_scene_file(f);
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered() && scene_ && !scene_->description.empty()) {
    ImGui::SetTooltip("%s", scene_->description.c_str());
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120.0f);
  int size[2] = {image_size_[0], image_size_[1]};
  if (size[0] <= 0 && scene_) {
    size[0] = scene_->image.width;
    size[1] = scene_->image.height;
  }
  ImGui::InputInt2("size", size);
  if (ImGui::IsItemDeactivatedAfterEdit() && size[0] > 0 && size[1] > 0 &&
      size[0] <= kMaxImageSide && size[1] <= kMaxImageSide) {
    image_size_[0] = size[0];
    image_size_[1] = size[1];
    mark_all_panes();
    shared_version_ = new_scene_version();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80.0f);
  if (ImGui::SliderInt("runs", &repeat_, 1, kMaxRepeatInWindow)) mark_all_panes();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("timed runs per pane; the time shown is their median");
  ImGui::SameLine();
  if (ImGui::Button("+ pane") && pane_count() < kMaxPanes) {
    const Pane& last = panes_.back();
    add_pane(last.family, last.stage, last.recipe);
    panes_.back().needs_run = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("- pane") && pane_count() > 1) panes_.pop_back();
  ImGui::SameLine();
  if (ImGui::Checkbox("link cameras", &cameras_linked_)) {
    if (!cameras_linked_) {
      for (Pane& p : panes_) p.camera = shared_camera_;
    }
    mark_all_panes();
  }
  ImGui::SameLine();
  if (ImGui::Button("lights")) light_editor_ = !light_editor_;
  ImGui::SameLine();
  if (ImGui::Button("weber ramp")) weber_ramp_ = !weber_ramp_;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the light editor: the scene's lights and ambient");
  ImGui::SameLine();
  if (ImGui::Button("reset camera")) {
    shared_camera_ = home_camera_;
    for (Pane& p : panes_) p.camera = home_camera_;
    shared_version_ = new_scene_version();
    mark_all_panes();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("on an image: drag to orbit, right-drag to pan, wheel to dolly");
  const RunnerStatus status = runner_.status();
  if (status.busy) {
    ImGui::SameLine();
    const float fraction = status.total > 0 ? float(status.done) / float(status.total) : 0.0f;
    const std::string text = status.running + " (" + std::to_string(status.done) + "/" +
                             std::to_string(status.total) + ")";
    ImGui::ProgressBar(fraction, {180.0f, 0.0f}, text.c_str());
    ImGui::SameLine();
    if (ImGui::Button("cancel")) cancel_runs();
  }
}

void WorkbenchApp::draw_pane(int k, float width, float image_height) {
  Pane& pane = panes_[static_cast<std::size_t>(k)];
  // Controls in a box of one height, so the images of all panes start on one line: as high as
  // the pane with the most options needs (two options a row).
  std::size_t rows = kMinOptionRows;
  for (const Pane& p : panes_) rows = std::max(rows, option_rows(p));
  const float controls_height =
      (kControlRows + static_cast<float>(rows)) * ImGui::GetFrameHeightWithSpacing();
  if (ImGui::BeginChild("controls", {0.0f, controls_height}, false)) draw_pane_controls(pane, k);
  ImGui::EndChild();
  if (!pane.output) {
    if (scene_) {
      ImGui::TextDisabled("running %s ...", pane.label().c_str());
    } else {
      ImGui::TextDisabled("no scene loaded");
    }
    return;
  }
  if (!pane.output->failure.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 110, 110, 255));
    ImGui::TextWrapped("%s: %s", pane.output->label.c_str(), pane.output->failure.c_str());
    ImGui::PopStyleColor();
    return;
  }
  draw_pane_image(pane, k, width, image_height);
  draw_pane_details(pane);
}

void WorkbenchApp::draw_pane_controls(Pane& pane, int k) {
  // The number ties the pane to its column in the summary table.
  ImGui::TextColored(kPaneHeading, "%d: %s", k + 1, pane.label().c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("recipe: %s", pane.recipe.label().c_str());
  if (pane.waiting_for != 0 && pane.output) {
    ImGui::SameLine();
    ImGui::TextDisabled("(updating)");
  }
  // The family: the stage the pane is about (its combo box comes first) and what its error is
  // measured against.
  ImGui::SetNextItemWidth(kFamilyComboWidth);
  std::vector<std::string> family_names, family_summaries;
  for (const PaneFamily* f : pane_families()) {
    family_names.push_back(f->name);
    family_summaries.push_back("error: " + f->summary);
  }
  std::string family = pane.family->name;
  if (combo("##family", family_names, family, family_summaries)) {
    pane.family = find_pane_family(family);
    pane.stage = pane.family->stage;
    pane.needs_run = true;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("error: %s", pane.family->summary.c_str());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::PushID(static_cast<int>(pane.stage));
  if (stage_combo("##lead", pane.recipe, pane.stage, "")) pane.needs_run = true;
  ImGui::PopID();
  draw_stage_options(pane, pane.stage);
  // The other stages, two a row, each named in its box.
  const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
  int shown = 0;
  for (const StageDescription& d : frame_stages()) {
    if (!has_combo(d.stage) || d.stage == pane.stage) continue;
    if (shown++ % 2 == 1) ImGui::SameLine();
    ImGui::PushID(static_cast<int>(d.stage));
    ImGui::SetNextItemWidth(half);
    if (stage_combo("##stage", pane.recipe, d.stage, d.name + ": ")) pane.needs_run = true;
    ImGui::PopID();
  }
  if (other_option_rows(pane) > 0) {
    // Folded by default: the pane's own stage is what it is about, and the image matters more.
    ImGui::SetNextItemOpen(pane.other_options);
    pane.other_options =
        ImGui::TreeNodeEx("options of the other stages", ImGuiTreeNodeFlags_NoTreePushOnOpen);
    if (pane.other_options) {
      for (const StageDescription& d : frame_stages()) {
        if (has_combo(d.stage) && d.stage != pane.stage) draw_stage_options(pane, d.stage);
      }
    }
  }
  for (ViewMode m : kViewModes) {
    if (ImGui::RadioButton(std::string(to_string(m)).c_str(), pane.view == m)) pane.view = m;
    ImGui::SameLine();
  }
  ImGui::NewLine();
  if (pane.view == ViewMode::heat && pane.output) {
    std::vector<std::string> layers;
    for (const PixelLayer& l : pane.output->layers) layers.push_back(l.name);
    std::string layer = pane.layer.empty() && !layers.empty() ? layers.front() : pane.layer;
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (combo("##layer", layers, layer)) pane.layer = layer;
  }
  if (pane.view == ViewMode::channels) {
    std::string chosen = channel_choice_from_string(pane.layer) ? pane.layer : "hsv/H";
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (combo("##channel", all_channel_choices(), chosen) || pane.layer != chosen)
      pane.layer = chosen;
  }
  if (pane.view == ViewMode::diff) {
    const int other = diff_partner(pane, k);
    if (other < 0) {
      ImGui::TextDisabled("a diff needs a second pane");
    } else {
      std::vector<std::string> others;
      for (int j = 0; j < pane_count(); ++j) {
        if (j != k) others.push_back(std::to_string(j + 1) + ": " + panes_[std::size_t(j)].label());
      }
      std::string chosen = std::to_string(other + 1) + ": " + panes_[std::size_t(other)].label();
      ImGui::SetNextItemWidth(-FLT_MIN);
      if (combo("##diff", others, chosen)) pane.diff_with = std::stoi(chosen) - 1;
    }
  }
}

void WorkbenchApp::draw_stage_options(Pane& pane, Stage stage) {
  const std::vector<StageAlgorithm> algorithms = stage_algorithms(stage);
  const StageAlgorithm* entry = chosen(algorithms, pane.recipe, stage);
  if (entry == nullptr || entry->options.empty()) return;
  // Two options a line: the panes are narrow and the image matters more. The option's name is
  // in the field's text, its help in the tooltip.
  OptionValues options = stage_options(pane.recipe, stage);
  const auto apply = [&](const OptionValues& edited) {
    try {
      set_stage(pane.recipe, stage, entry->name, edited);
      pane.needs_run = true;
    } catch (const UsageError&) {
      // resolve_options() says what is valid; the field keeps its old value.
    }
  };
  const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
  ImGui::PushID(static_cast<int>(stage));
  for (std::size_t n = 0; n < entry->options.size(); ++n) {
    const OptionSpec& o = entry->options[n];
    const std::string value = options[o.name];
    if (n % 2 == 1) ImGui::SameLine();
    ImGui::PushID(o.name.c_str());
    if (!o.choices.empty()) {
      ImGui::SetNextItemWidth(half);
      const std::string preview = o.name + ": " + value;
      if (ImGui::BeginCombo("##choice", preview.c_str())) {
        for (const std::string& choice : o.choices) {
          if (ImGui::Selectable(choice.c_str(), choice == value) && choice != value) {
            OptionValues edited = options;
            edited[o.name] = choice;
            apply(edited);
          }
        }
        ImGui::EndCombo();
      }
    } else {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%s", value.c_str());
      ImGui::TextUnformatted(o.name.c_str());
      ImGui::SameLine();
      const float label = ImGui::CalcTextSize(o.name.c_str()).x + ImGui::GetStyle().ItemSpacing.x;
      ImGui::SetNextItemWidth(std::max(half - label, kMinFieldWidth));
      ImGui::InputText("##text", buffer, sizeof buffer);
      if (ImGui::IsItemDeactivatedAfterEdit()) {
        OptionValues edited = options;
        edited[o.name] = buffer;
        apply(edited);
      }
    }
    ImGui::PopID();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %s", o.name.c_str(), o.help.c_str());
  }
  ImGui::PopID();
}

void WorkbenchApp::update_texture(Pane& pane, int k) {
  ViewRequest request;
  request.mode = pane.view;
  request.layer = pane.layer;
  // One scale for all panes, so equal colours mean equal values across the panes.
  for (const Pane& p : panes_) {
    if (!p.output || !p.output->failure.empty()) continue;
    request.heat_max = std::max(request.heat_max, layer_max(*p.output, pane.layer));
    request.error_max = std::max(request.error_max, error_max(*p.output));
  }
  if (const int other = diff_partner(pane, k); pane.view == ViewMode::diff && other >= 0) {
    request.other = panes_[std::size_t(other)].output.get();
  }
  const std::string key = std::to_string(reinterpret_cast<std::uintptr_t>(pane.output.get())) +
                          "|" + std::string(to_string(request.mode)) + "|" + request.layer + "|" +
                          std::to_string(request.heat_max) + "|" +
                          std::to_string(request.error_max) + "|" +
                          std::to_string(reinterpret_cast<std::uintptr_t>(request.other));
  if (key == pane.texture_key) return;
  pane.view_shown = make_view(*pane.output, request);
  pane.texture->upload(pane.view_shown.image);
  pane.texture_key = key;
}

int WorkbenchApp::diff_partner(const Pane& pane, int k) const {
  if (pane_count() < 2) return -1;
  if (pane.diff_with >= 0 && pane.diff_with != k && pane.diff_with < pane_count())
    return pane.diff_with;
  return (k + 1) % pane_count();
}

void WorkbenchApp::move_camera(Pane& pane, float image_height) {
  const ImGuiIO& io = ImGui::GetIO();
  Camera& camera = camera_of(pane);
  const Camera before = camera;
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    camera = orbit(camera, -io.MouseDelta.x * kOrbitRadiansPerPixel,
                   io.MouseDelta.y * kOrbitRadiansPerPixel);
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
    camera = pan(camera, -io.MouseDelta.x / image_height, io.MouseDelta.y / image_height);
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f)
    camera = dolly(camera, io.MouseWheel * kDollyPerWheelStep);
  if (same_camera(before, camera)) return;
  if (cameras_linked_) {
    shared_version_ = new_scene_version();
    for (Pane& p : panes_) p.needs_run = true;
  } else {
    pane.camera_version = new_scene_version();
    pane.needs_run = true;
  }
}

void WorkbenchApp::draw_pane_image(Pane& pane, int k, float width, float image_height) {
  const PaneOutput& out = *pane.output;
  update_texture(pane, k);
  const float scale =
      std::max(std::min(width / float(out.width), image_height / float(out.height)), kMinScale);
  const ImVec2 size{float(out.width) * scale, float(out.height) * scale};
  ImGui::InvisibleButton("image", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const ImVec2 origin = ImGui::GetItemRectMin();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(pane.texture->id())),
                 origin, {origin.x + size.x, origin.y + size.y});
  if (ImGui::IsItemHovered()) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    hovered_next_ = {std::clamp(int((mouse.x - origin.x) / scale), 0, out.width - 1),
                     std::clamp(int((mouse.y - origin.y) / scale), 0, out.height - 1)};
  }
  move_camera(pane, size.y);
  const ImageCanvas canvas{draw, origin, scale};
  if (pane.show_trace && out.trace_steps() > 0) {
    if (hovered_.second >= 0 && !pane.player.playing()) {
      if (const auto step = out.step_for_row(hovered_.second)) pane.player.set_step(*step);
    }
    draw->PushClipRect(origin, {origin.x + size.x, origin.y + size.y}, true);
    draw_trace(out, canvas, pane.player.step());
    draw->PopClipRect();
  }
  const auto [hx, hy] = hovered_;
  if (hx >= 0 && hx < out.width && hy >= 0 && hy < out.height) {
    // The same pixel is marked in every pane.
    draw->AddRect(canvas.at(hx - 1, hy - 1), canvas.at(hx + 2, hy + 2), kProbeMark, 0.0f, 0, 2.0f);
  }
  ImGui::TextWrapped("%s", pane.view_shown.caption.c_str());
}

void WorkbenchApp::draw_pane_details(Pane& pane) {
  const PaneOutput& out = *pane.output;
  const auto [hx, hy] = hovered_;
  if (hx >= 0 && hx < out.width && hy >= 0 && hy < out.height) {
    std::string text = "pixel (" + std::to_string(hx) + ", " + std::to_string(hy) + ")";
    for (const std::string& line : out.probe(hx, hy)) text += "\n  " + line;
    ImGui::TextUnformatted(text.c_str());
  } else {
    ImGui::TextDisabled("hover an image to probe a pixel");
  }
  if (out.trace_steps() > 0) {
    ImGui::Checkbox("replay steps", &pane.show_trace);
    if (pane.show_trace) {
      ImGui::SameLine();
      if (ImGui::Button(pane.player.playing() ? "pause" : "play")) {
        if (pane.player.playing()) {
          pane.player.pause();
        } else {
          if (pane.player.step() + 1 >= pane.player.steps()) pane.player.set_step(0);
          pane.player.play();
        }
      }
      ImGui::SameLine();
      ImGui::SetNextItemWidth(-FLT_MIN);
      float speed = static_cast<float>(pane.player.steps_per_second);
      if (ImGui::SliderFloat("##speed", &speed, 1.0f, 10000.0f, "%.0f steps/s",
                             ImGuiSliderFlags_Logarithmic)) {
        pane.player.steps_per_second = speed;
      }
      int step = static_cast<int>(pane.player.step());
      ImGui::SetNextItemWidth(-FLT_MIN);
      if (ImGui::SliderInt("##step", &step, 0, static_cast<int>(pane.player.steps()) - 1,
                           "step %d")) {
        pane.player.set_step(static_cast<std::size_t>(step));
      }
      ImGui::TextWrapped("%s", out.describe_step(pane.player.step()).c_str());
    }
    ImGui::TextDisabled("%s", out.trace_note().c_str());
  }
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersOuter;
  const float height = std::max(ImGui::GetContentRegionAvail().y, kMinCountersHeight);
  if (ImGui::BeginTable("counters", 2, flags, {0.0f, height})) {
    ImGui::TableSetupColumn("counter", ImGuiTableColumnFlags_WidthStretch, kCounterNameWeight);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    const auto row = [](const std::string& name, const std::string& value) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(value.c_str());
    };
    row("time",
        format_ms(out.time.median_ms) + " ms (median of " + std::to_string(out.time.repeat) + ")");
    row("differs from " + out.reference, std::to_string(out.pixels_differing) + " px");
    for (const Counter& c : out.counters.all())
      row(short_counter_name(c.name), format_value(c.value));
    ImGui::EndTable();
  }
}

void WorkbenchApp::draw_bottom() {
  const float width = ImGui::GetContentRegionAvail().x;
  std::vector<const PaneOutput*> outputs;
  for (const Pane& p : panes_) outputs.push_back(p.output.get());
  const std::vector<std::string> labels = distinguishing_labels(outputs);
  // Panes that measure an image error (texture, shading) are ranked by its RMSE.
  bool any = false, all_rmse = true;
  for (const PaneOutput* out : outputs) {
    if (out == nullptr || !out->failure.empty()) continue;
    any = true;
    all_rmse = all_rmse && out->counters.has("error/rmse");
  }
  const bool by_rmse = any && all_rmse;
  const ErrorAxis axis =
      by_rmse ? ErrorAxis{"RMSE against the reference (sRGB 0..1)", false} : ErrorAxis{};
  std::vector<ScatterPoint> points;
  for (std::size_t k = 0; k < panes_.size(); ++k) {
    const PaneOutput* out = outputs[k];
    if (out != nullptr && out->failure.empty()) {
      const double error = by_rmse ? out->counters.get("error/rmse") : out->fraction_differing;
      points.push_back(
          {labels[k], scene_path_.filename().string(), out->time.median_ms, error, false});
    }
  }
  if (ImGui::BeginChild("summary", {width * (1.0f - kPlotShare), 0.0f}, true))
    draw_summary_table(outputs);
  ImGui::EndChild();
  ImGui::SameLine();
  if (ImGui::BeginChild("plot", {0.0f, 0.0f}, true)) {
    char path[512];
    std::snprintf(path, sizeof path, "%s", bench_path_text_.c_str());
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
    if (ImGui::InputTextWithHint("##bench", "bench.json of workbench bench", path, sizeof path,
                                 ImGuiInputTextFlags_EnterReturnsTrue)) {
      bench_path_text_ = path;
      load_bench(bench_path_text_);
    } else {
      bench_path_text_ = path;
    }
    if (!bench_points_.empty()) {
      std::vector<std::string> scenes{"(none)"};
      for (const ScatterPoint& p : bench_points_) {
        if (std::find(scenes.begin(), scenes.end(), p.scene) == scenes.end())
          scenes.push_back(p.scene);
      }
      std::string shown = bench_scene_.empty() ? "(none)" : bench_scene_;
      ImGui::SameLine();
      ImGui::SetNextItemWidth(-FLT_MIN);
      if (combo("##bench_scene", scenes, shown)) bench_scene_ = shown == "(none)" ? "" : shown;
      for (const ScatterPoint& p : bench_points_) {
        if (p.scene == bench_scene_) points.push_back(p);
      }
    }
    if (!bench_error_.empty())
      ImGui::TextColored({1.0f, 0.45f, 0.45f, 1.0f}, "%s", bench_error_.c_str());
    draw_scatter_plot(points, ImGui::GetContentRegionAvail(), axis);
  }
  ImGui::EndChild();
}

void WorkbenchApp::draw_weber_ramp() {
  ImGui::SetNextWindowPos({kLightEditorMargin * 4.0f, kLightEditorMargin * 6.0f},
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(1.0f);  // the grey levels are the point: nothing may show through
  if (!ImGui::Begin("weber ramp", &weber_ramp_,
                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  ImGui::SetNextItemWidth(200.0f);
  ImGui::SliderInt("levels n", &weber_levels_, 2, 32);
  ImGui::SetNextItemWidth(200.0f);
  ImGui::SliderFloat("darkest Y0", &weber_y0_, 0.001f, 0.5f, "%.3f", ImGuiSliderFlags_Logarithmic);
  ImGui::TextUnformatted("top: Y_i = Y0^((n-i)/n), equal ratios; below: equal differences");
  const std::string key = std::to_string(weber_levels_) + "|" + std::to_string(weber_y0_);
  if (!weber_texture_) weber_texture_ = std::make_unique<GlTexture>(gl_);
  if (key != weber_key_) {
    static const TextRenderer text;
    const Image8 ramp = weber_ramp_image(weber_levels_, double(weber_y0_), text);
    weber_texture_->upload(ramp);
    weber_size_ = {float(ramp.width), float(ramp.height)};
    weber_key_ = key;
  }
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(weber_texture_->id())),
               weber_size_);
  ImGui::End();
}

void WorkbenchApp::draw_light_editor() {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(
      {viewport->WorkPos.x + viewport->WorkSize.x - kLightEditorWidth - kLightEditorMargin,
       viewport->WorkPos.y + kLightEditorMargin * 4.0f},
      ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({kLightEditorWidth, kLightEditorHeight}, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("lights", &light_editor_, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  if (!scene_) {
    ImGui::TextDisabled("no scene loaded");
    ImGui::End();
    return;
  }
  // Edited as copies, then handed to the one scene every pane runs on.
  std::vector<Light> lights = scene_->lights;
  glm::dvec3 ambient = scene_->ambient;
  bool changed = false;
  const auto colour = [&](const char* label, glm::dvec3& value) {
    float c[3] = {float(value.x), float(value.y), float(value.z)};
    if (!ImGui::ColorEdit3(label, c, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)) return;
    value = {std::max(double(c[0]), 0.0), std::max(double(c[1]), 0.0), std::max(double(c[2]), 0.0)};
    changed = true;
  };
  const double zero = 0.0;
  colour("ambient Ia", ambient);
  if (lights.empty()) {
    ImGui::TextWrapped("no lights: a white directional headlight from the eye lights the scene");
  }
  std::optional<std::size_t> removed;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    Light& light = lights[i];
    ImGui::PushID(static_cast<int>(i));
    const std::string header =
        "light " + std::to_string(i) + ": " + std::string(to_string(light.kind)) + "###light";
    if (ImGui::CollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      std::string kind(to_string(light.kind));
      std::vector<std::string> kinds;
      for (LightKind k : kLightKinds) kinds.push_back(std::string(to_string(k)));
      if (combo("kind", kinds, kind)) {
        light.kind = *light_kind_from_string(kind);
        changed = true;
      }
      if (light.kind != LightKind::directional) {
        changed |= ImGui::DragScalarN("position", ImGuiDataType_Double, &light.position[0], 3,
                                      kPositionSpeed, nullptr, nullptr, "%.2f");
      }
      if (light.kind != LightKind::point) {
        if (ImGui::DragScalarN("direction", ImGuiDataType_Double, &light.direction[0], 3,
                               kDirectionSpeed, nullptr, nullptr, "%.3f")) {
          // Where the light travels: a unit vector (light_term() takes -direction as L).
          if (glm::length(light.direction) > 0.0) light.direction = glm::normalize(light.direction);
          changed = true;
        }
      }
      colour("colour Ip", light.intensity);
      if (light.kind != LightKind::directional) {
        double c[3] = {light.c0, light.c1, light.c2};
        if (ImGui::DragScalarN("c0 c1 c2", ImGuiDataType_Double, c, 3, kAttenuationSpeed, &zero,
                               nullptr, "%.3f")) {
          for (double& v : c) v = std::max(v, 0.0);
          if (c[0] + c[1] + c[2] > 0.0) {  // not all 0, as the scene file requires
            light.c0 = c[0], light.c1 = c[1], light.c2 = c[2];
            changed = true;
          }
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("f(d) = min(1 / (c0 + c1 d + c2 d^2), 1)");
      }
      if (light.kind == LightKind::spot) {
        changed |= ImGui::DragScalar("cutoff (deg)", ImGuiDataType_Double, &light.spot_cutoff_deg,
                                     kAngleSpeed, &zero, &kMaxSpotCutoff, "%.1f");
        changed |= ImGui::DragScalar("exponent", ImGuiDataType_Double, &light.spot_exponent,
                                     kAngleSpeed, &zero, &kMaxSpotExponent, "%.1f");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("inside the cone: cos(angle)^exponent");
      }
      if (ImGui::Button("remove")) removed = i;
    }
    ImGui::PopID();
  }
  if (removed) {
    lights.erase(lights.begin() + static_cast<std::ptrdiff_t>(*removed));
    changed = true;
  }
  if (ImGui::Button("+ light")) {
    Light light;  // a white point light at the eye, unattenuated
    light.position = shared_camera_.eye;
    light.origin = "lights[" + std::to_string(lights.size()) + "]";
    lights.push_back(light);
    changed = true;
  }
  ImGui::TextDisabled("saving the scene file replaces these edits");
  if (changed) set_lighting(std::move(lights), ambient);
  ImGui::End();
}

}  // namespace cgw::gui
