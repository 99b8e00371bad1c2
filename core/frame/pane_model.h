// A pane of the workbench window, without the window: what a pane asks for, running it, and
// everything it shows but the drawing. The window (workbench/gui) adds only ImGui and GL.
//   1. a pane is a recipe (frame/recipe.h) and a family: the family names the stage the pane is
//      about (visibility, the texture filter, shading) and so the reference its error is measured
//      against; its algorithm and options set that stage, the other stages come from the recipe,
//   2. the frame: render_frame() with the pane's recipe, `repeat` times (medians); one more,
//      untimed run of the visibility algorithm records its steps,
//   3. the family's reference, computed once per scene version and shared by the panes:
//      visibility: ray casting's ids (the error: where the ids differ, by how much depth),
//      texture: the texture truth of texture_experiment.h (the error: the filter's texels),
//      shading: the same recipe shaded `exact`ly (reference_recipe(); the error: the colours),
//   4. what the views read: the image (render_frame's), per-pixel layers for heat maps, the error
//      per pixel, what "the same pixel" means between two panes (diff), counters and time,
//   5. what the probe says about one pixel: polygon, depth, world point, layers, texels and, on
//      a lit pane, the illumination equation at the pixel term by term (describe_lighting_at()).
#pragma once

#include <atomic>
#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accel/screen_ray_caster.h"
#include "frame/render_frame.h"
#include "measure/visualize.h"
#include "texture/texture_experiment.h"
#include "visibility/trace.h"

namespace cgw {

// 1. Families: which stage a pane is about and what it is measured against.
struct PaneFamily {
  std::string name;     // as in a pane spec: "texture/trilinear"
  Stage stage;          // the stage its algorithms are
  std::string summary;  // one line: what the pane's error is
};
// visibility, texture, shading: in combo-box order; the first is the default.
const std::vector<const PaneFamily*>& pane_families();
const PaneFamily* find_pane_family(std::string_view name);  // null when unknown
// The family a pane varying `stage` is measured in: cull and visibility in visibility's, the
// filter in texture's, interpolation, shading and illumination in shading's.
const PaneFamily& pane_family_of(Stage stage);

// A stage's algorithms as a combo box lists them: from the stage's registry (stage_values()).
struct StageAlgorithm {
  std::string name;
  std::string summary;
  std::vector<OptionSpec> options;
  bool is_reference = false;
};
std::vector<StageAlgorithm> stage_algorithms(Stage stage);
// The choice of `stage` in `recipe` (null for the stages without options: cull, interpolation).
Choice* stage_choice(Recipe& recipe, Stage stage);
const Choice* stage_choice(const Recipe& recipe, Stage stage);
// Sets `stage` to `algorithm` with `options` (completed with the defaults; UsageError when one is
// not valid); the choice's label names the options that differ from the defaults.
void set_stage(Recipe& recipe, Stage stage, const std::string& algorithm,
               const OptionValues& options);
// The options of the stage's choice, defaults included.
OptionValues stage_options(const Recipe& recipe, Stage stage);

// "zbuffer:depth-format=fixed16": the name and the options that differ from the defaults.
std::string pane_label(const std::string& algorithm, const OptionValues& options,
                       const std::vector<OptionSpec>& specs);
// A pane's label: the value of its own stage first, then every other stage that differs from
// its default, named ("warnock", "flat / illumination phong" ...), as the summary table and the
// plot name it.
std::string pane_label(const Recipe& recipe, Stage stage);
// For narrow places (table headers, plot points): "zbuffer:depth-format=fixed16" -> "zbuffer
// fixed16".
std::string short_label(const std::string& label);

// "[FAMILY/]ALGORITHM[:OPTION=VALUE...]", e.g. "zbuffer:depth-format=fixed16", "texture/ewa",
// "shading/gouraud". With FAMILY, ALGORITHM sets that family's stage; without, it sets
// `bare_stage` (the stage `--vary` names; visibility by default) in that stage's family.
// Options are completed with their defaults. Throws UsageError naming what is valid.
struct PaneSpec {
  const PaneFamily* family = nullptr;
  std::string algorithm;
  OptionValues options;
  Stage stage = Stage::visibility;
};
PaneSpec parse_pane_spec(const std::string& text, Stage bare_stage = Stage::visibility);

// A scene version never handed out before in this process. It changes whenever the scene, its
// lights, its camera or its size changes, so that references are cached under it.
std::uint64_t new_scene_version();

// One pane's job: the family's algorithm with its options (the value of `stage`, by default the
// family's own), set in `recipe`, whose other stages stay as they are.
struct PaneRequest {
  std::string algorithm;
  OptionValues options;
  std::uint64_t scene_version = 0;
  int repeat = 1;            // timed runs; the time shown is their median
  bool record_trace = true;  // one more, untimed run records the visibility algorithm's steps
  // Steps kept. A step is a small JSON object (some 300 bytes), so this bounds a pane's trace to
  // a few tens of MB; it is `workbench render --trace`'s default too.
  std::size_t trace_limit = 100'000;
  Recipe recipe{};               // the other stages
  std::optional<Stage> stage{};  // the stage `algorithm` sets; empty: the family's
};

// A per-pixel counter as an image of counts (shown as a heat map, with its colour bar).
struct PixelLayer {
  std::string name;
  std::vector<std::uint32_t> values;
  HeatAxis axis{};  // its unit and scale (texel fetches: log), for the map and its bar
};

// 5. The illumination equation at one pixel, term by term (illumination_model.h):
//   I = E + Ia Ka + sum_i f(d_i) S_i Ip_i [ Kd (N . L_i) + Ks spec_i^n ]
// evaluated as phong shading does at a pixel: the surface buffer's world point, its interpolated
// normal renormalised, the vector to the eye, the polygon's reflectance (a texel in place of Ka
// and Kd where the pixel is textured), the frame's illumination model and the scene's lights.
struct LightAtPixel {
  std::string light;  // "light 0" (its index), or "headlight" for a scene without lights
  LightKind kind = LightKind::point;
  glm::dvec3 to_light{0.0};   // L, unit
  glm::dvec3 halfway{0.0};    // H = (L + V) / |L + V|
  glm::dvec3 reflected{0.0};  // R = 2 (N . L) N - L
  double distance = 0.0;      // to the light; 0 for a directional light
  double n_dot_l = 0.0, r_dot_v = 0.0, n_dot_h = 0.0;
  double attenuation = 1.0;  // f(d) = min(1 / (c0 + c1 d + c2 d^2), 1); 1 for a directional light
  double cone = 1.0;     // a spot light's S: 0 outside the cutoff, else cos^exponent; 1 otherwise
  bool reaches = false;  // N . L > 0 and inside the cone: the light's terms count
  double specular_base =
      0.0;  // what the model raises to n: R . V (phong), N . H (blinn), none (lambert)
  glm::dvec3 diffuse{0.0};   // f(d) S Ip Kd (N . L)
  glm::dvec3 specular{0.0};  // f(d) S Ip Ks base^n
};

struct LightingAtPixel {
  int x = 0, y = 0;
  PolygonId id = kBackgroundId;
  std::string polygon;       // its name, else where it comes from in the file
  std::string material;      // its material's name, or "default (its colour)"
  bool textured = false;     // Ka and Kd are the texel
  std::string model;         // the illumination model
  glm::dvec3 position{0.0};  // world space
  glm::dvec3 normal{0.0};    // N: interpolated, renormalised, facing the eye
  glm::dvec3 to_eye{0.0};    // V
  Reflectance reflectance;
  glm::dvec3 emission{0.0};  // E
  glm::dvec3 ambient{0.0};   // Ia Ka
  std::vector<LightAtPixel> lights;
  glm::dvec3 total{0.0};   // E + Ia Ka + the lights' terms, linear, not clamped
  glm::dvec3 shaded{0.0};  // what the frame's shading method gave the pixel
};

// Null where the frame has no surface buffer (its shading method needs none) or the pixel sees no
// polygon. `scene` is the one the frame was rendered from.
std::optional<LightingAtPixel> describe_lighting_at(const Frame& frame, const Scene& scene, int x,
                                                    int y);
// The same from `surface`, built for the frame's ids (for a method that needs no buffer: flat).
std::optional<LightingAtPixel> describe_lighting_at(const Frame& frame,
                                                    const SurfaceBuffer& surface,
                                                    const Scene& scene, int x, int y);
// The same as lines of text, for the probe.
std::vector<std::string> lighting_lines(const LightingAtPixel& lighting);

// 4. What a pane shows.
class PaneOutput {
 public:
  std::string label;    // pane_label(recipe, stage)
  std::string failure;  // non-empty: the run failed with this message; nothing below is valid
  const PaneFamily* family = nullptr;
  Stage stage = Stage::visibility;
  Recipe recipe;
  int width = 0, height = 0;
  Image8 image;  // render_frame's, sRGB
  std::vector<PixelLayer>
      layers;                // per-pixel counters; [0], the family's own, is the default heat map
  std::string layers_note;   // non-empty: a layer left out, and why (a truncated trace)
  std::string reference;     // what the error is measured against
  std::vector<float> error;  // per pixel, 0 where the pixel agrees with the reference
  // Texture panes: per pixel, the luma of the filter's texels minus the truth's (positive:
  // brighter than the truth), 0 where untextured; the error view shows it on a diverging map.
  std::vector<float> signed_error;
  std::string error_meaning;  // what the error values are, for the legend
  std::uint64_t pixels_differing = 0;
  double fraction_differing = 0.0;
  // What "the same pixel" means between two panes of this family (visibility: the polygon id;
  // texture and shading: the colour).
  std::vector<std::uint32_t> identity;
  CounterSet counters;
  TimingStats time;  // of the family's stage

  // What it was made from (null in a failed output).
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const ScreenScene> screen;
  std::shared_ptr<const Frame> frame;
  std::shared_ptr<const VisibilityFrame> reference_ids;    // visibility
  std::shared_ptr<const TextureExperiment> texture_truth;  // texture
  std::shared_ptr<const Frame> reference_frame;            // shading
  std::vector<Rgb8> polygon_colors;                        // by id - 1, as unlit
  std::vector<std::string> polygon_names;  // by id - 1: the file's name, else its origin
  std::optional<Trace> trace;
  std::vector<std::size_t> row_steps;  // by image row: first scanline step there, or npos

  // Lines that describe pixel (x, y): "id 3 (name), depth 0.5123", ... and on a lit pane the
  // lighting there (lighting_lines()).
  std::vector<std::string> probe(int x, int y) const;
  // On a lit pane: the illumination equation at the pixel as phong evaluates it (a flat pane's
  // frame has no surface buffer; one is built for the probe the first time it is asked).
  std::optional<LightingAtPixel> lighting(int x, int y) const;
  bool lit() const { return frame && frame->shaded.counts.evaluations > 0; }
  // On a ray-traced pane: pixel (x, y)'s tree of rays, traced again as the frame traced it (the
  // last one asked is kept; asked from one thread, as the probe is).
  std::optional<RayTree> ray_tree(int x, int y) const;
  std::size_t trace_steps() const { return trace ? trace->events().size() : 0; }
  std::string trace_note() const;  // e.g. "first 200000 of 512000 steps kept"
  // Step `step` in words (visibility/trace_steps.h), e.g. "painter: swap P=3 Q=5 (...)".
  std::string describe_step(std::size_t step) const;
  // The step that shows image row `row` (a scanline's), when the trace has one.
  std::optional<std::size_t> step_for_row(int row) const;

 private:
  // Built on the first probe (which the window asks from one thread): what is under the pixel
  // in world terms, by the same pick() as `workbench pick`.
  mutable std::shared_ptr<const ScreenRayCaster> picker_;
  mutable std::shared_ptr<const SurfaceBuffer> surface_;
  mutable std::shared_ptr<const RayTree> ray_tree_;
};

// A run that failed: only its label and message.
std::shared_ptr<const PaneOutput> failed_output(const std::string& label,
                                                const std::string& message);

// The message a texture pane shows for a scene without textured polygons.
inline constexpr const char* kNoTexturesMessage =
    "this scene has no textured polygons: open a textured scene (scenes/texture_*.json)";

// 3. The families' references, kept per scene version (linked panes share one), thread-safe.
class PaneReferences {
 public:
  std::shared_ptr<const VisibilityFrame> visibility(std::uint64_t version,
                                                    const ScreenScene& screen);
  std::shared_ptr<const TextureExperiment> texture(std::uint64_t version, const Scene& scene);
  // The frame of `recipe` (a reference recipe), by its label and the visibility options.
  std::shared_ptr<const Frame> shading(std::uint64_t version, const Scene& scene,
                                       const ScreenScene& screen, const Recipe& recipe,
                                       const std::vector<Texture>* textures);

 private:
  std::mutex mutex_;
  std::map<std::uint64_t, std::shared_ptr<const VisibilityFrame>> visibility_;
  std::map<std::uint64_t, std::shared_ptr<const TextureExperiment>> texture_;
  std::map<std::pair<std::uint64_t, std::string>, std::shared_ptr<const Frame>> shading_;
};
// The references every pane of this process shares.
PaneReferences& shared_pane_references();

// 2. Runs one pane. Returns null when `cancel` was set between its steps; throws UsageError for
// bad options and AlgorithmError when an algorithm refuses.
std::shared_ptr<const PaneOutput> run_pane(const Scene& scene, const PaneFamily& family,
                                           const PaneRequest& request,
                                           const std::atomic<bool>& cancel,
                                           PaneReferences& references = shared_pane_references());

// Per-pixel counters recovered from a complete trace (the level of Warnock's window that
// decided each pixel); none when the trace is truncated. The z-buffer's depth writes per pixel
// are counted by its traced run itself, so they do not depend on the trace's length.
std::vector<PixelLayer> layers_from_trace(const Trace& trace, int width, int height);
// The names of the layers layers_from_trace() gives for a complete trace of this kind.
std::vector<std::string> trace_layer_names(const Trace& trace);
// By image row, the first step of a scanline or interval event on it (npos where none).
std::vector<std::size_t> scanline_steps_by_row(const Trace& trace, int height);

}  // namespace cgw
