#include "texture/texture_experiment.h"

#include <algorithm>
#include <sstream>

#include "family/choice.h"
#include "family/experiment.h"
#include "texture/checker_closed_form.h"
#include "texture/texture_source.h"
#include "visibility/run.h"

namespace cgw {

std::vector<TextureChoice> parse_texture_choices(const std::string& list) {
  std::vector<TextureChoice> out;
  for (const std::string& item : split_list(list.empty() ? "all" : list, ',')) {
    if (item.empty()) continue;
    if (item == "scene") {  // each polygon's own "filter", else trilinear
      out.push_back({"", {}, "scene"});
      continue;
    }
    for (Choice& c : parse_choices(TextureFilterRegistry::instance(), item)) {
      out.push_back({c.name, std::move(c.options), c.label});
    }
  }
  return out;
}

TextureExperiment prepare_texture_experiment(const Scene& scene, int supersample,
                                             bool with_gaussian_truth, const Choice& visibility) {
  TextureExperiment e;
  e.screen = build_screen_scene(scene);
  e.visible = run_visibility(VisibilityRegistry::instance().get(visibility.name),
                             visibility.options, e.screen)
                  .frame;
  e.textures = make_scene_textures(scene);
  e.supersampled = supersampled_truth(scene, e.screen, e.visible, e.textures, supersample);
  e.closed_form = checker_closed_form_truth(scene, e.screen, e.visible);
  e.truth = e.supersampled;
  for (std::size_t k = 0; k < e.truth.color.size(); ++k) {
    if (!e.closed_form.textured[k]) continue;
    e.truth.color[k] = e.closed_form.color[k];
    ++e.closed_form_pixels;
  }
  e.truth.sample_ms += e.closed_form.sample_ms;
  e.truth.counters.set("truth/closed_form_pixels", static_cast<double>(e.closed_form_pixels));
  e.truth.counters.set("truth/closed_form_squares",
                       e.closed_form.counters.get("texture/closed_form_squares"));
  e.truth.counters.set("truth/closed_form_over_budget_pixels",
                       e.closed_form.counters.get("texture/closed_form_over_budget_pixels"));
  if (e.closed_form_pixels > 0) {
    e.supersampled_vs_closed_form =
        image_error(e.supersampled.color, e.closed_form.color, e.closed_form.textured,
                    e.truth.width, e.truth.height);
  }
  if (with_gaussian_truth) {
    TruthOptions gaussian{supersample};
    gaussian.weight = TruthWeight::gaussian;
    e.gaussian_truth = supersampled_truth(scene, e.screen, e.visible, e.textures, gaussian);
  }
  return e;
}

std::string TextureExperiment::truth_label() const {
  const std::size_t textured = static_cast<std::size_t>(
      std::count(truth.textured.begin(), truth.textured.end(), std::uint8_t{1}));
  const std::string n =
      std::to_string(static_cast<int>(supersampled.counters.get("texture/supersample_per_axis")));
  const std::string sampled = "supersampled " + n + "x" + n;
  const auto over =
      static_cast<std::size_t>(closed_form.counters.get("texture/closed_form_over_budget_pixels"));
  const std::string budget =
      over == 0 ? ""
                : " (the closed form's budget of " + std::to_string(kClosedFormSquareBudget) +
                      " squares ran out: " + std::to_string(over) + " pixels supersampled)";
  if (closed_form_pixels == 0) return sampled + budget;
  if (closed_form_pixels >= textured) return "closed-form checker";
  return "closed-form checker on " + std::to_string(closed_form_pixels) + " of " +
         std::to_string(textured) + " pixels, " + sampled + " elsewhere" + budget;
}

namespace {
// Step 4's two halves: the filter over every textured pixel, timed; its error against the truths.
TextureResult sample_choice(const Scene& scene, const TextureExperiment& e,
                            const TextureChoice& choice, int repeat, Derivatives derivatives,
                            int threads) {
  TextureResult r;
  r.choice = choice;
  std::vector<double> times;
  for (int k = 0; k < repeat; ++k) {
    r.frame = render_textured(
        scene, e.screen, e.visible, e.textures,
        {choice.filter, choice.options, FilterChoice{}.fallback, derivatives, threads});
    times.push_back(r.frame.sample_ms);
  }
  r.time = summarize_times(times);
  const double samples = r.frame.counters.get("texture/samples");
  r.ns_per_sample = samples > 0 ? r.time.median_ms * 1e6 / samples : 0.0;
  return r;
}

void measure_choice(TextureResult& r, const TextureExperiment& e) {
  r.error =
      image_error(r.frame.color, e.truth.color, e.truth.textured, e.truth.width, e.truth.height);
  r.error_supersampled = e.closed_form_pixels == 0
                             ? r.error
                             : image_error(r.frame.color, e.supersampled.color,
                                           e.supersampled.textured, e.truth.width, e.truth.height);
  if (e.gaussian_truth) {
    r.error_gaussian = image_error(r.frame.color, e.gaussian_truth->color,
                                   e.gaussian_truth->textured, e.truth.width, e.truth.height);
  }
}
}  // namespace

TextureResult run_texture_choice(const Scene& scene, const TextureExperiment& e,
                                 const TextureChoice& choice, int repeat, Derivatives derivatives,
                                 int threads) {
  TextureResult r = sample_choice(scene, e, choice, repeat, derivatives, threads);
  measure_choice(r, e);
  return r;
}

TextureExperiment run_texture_experiment(const Scene& scene,
                                         const std::vector<TextureChoice>& choices, int supersample,
                                         int repeat, Derivatives derivatives,
                                         bool with_gaussian_truth, const Choice& visibility) {
  TextureExperiment e =
      prepare_texture_experiment(scene, supersample, with_gaussian_truth, visibility);
  // The reference is the truth prepared above, the same for every filter.
  ExperimentSteps<TextureChoice, TextureResult, const TextureExperiment*> steps;
  steps.run = [&](const TextureChoice& c) {
    return sample_choice(scene, e, c, repeat, derivatives, 1);
  };
  steps.reference_key = [](const TextureChoice&, const TextureResult&) {
    return std::string("truth");
  };
  steps.make_reference = [&](const std::string&, const std::vector<TextureResult>&) { return &e; };
  steps.measure = [](TextureResult& r, const TextureExperiment* truth) {
    measure_choice(r, *truth);
  };
  e.results = run_experiment(choices, steps).results;
  return e;
}

}  // namespace cgw
