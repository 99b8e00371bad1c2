#include "texture/texture_experiment.h"

#include <algorithm>
#include <sstream>

#include "texture/texture_source.h"
#include "visibility/run.h"

namespace cgw {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, separator);) out.push_back(item);
  return out;
}

}  // namespace

std::vector<TextureChoice> parse_texture_choices(const std::string& list) {
  const TextureFilterRegistry& registry = TextureFilterRegistry::instance();
  std::vector<TextureChoice> out;
  for (const std::string& item : split(list.empty() ? "all" : list, ',')) {
    if (item.empty()) continue;
    if (item == "all") {
      for (const std::string& name : registry.names()) out.push_back({name, {}, name});
      continue;
    }
    if (item == "scene") {  // each polygon's own "filter", else trilinear
      out.push_back({"", {}, "scene"});
      continue;
    }
    const std::vector<std::string> parts = split(item, ':');
    TextureChoice choice{registry.get(parts[0]).name, {}, item};
    for (std::size_t k = 1; k < parts.size(); ++k) {
      const auto eq = parts[k].find('=');
      if (eq == std::string::npos) throw UsageError("'" + item + "': expected NAME:OPTION=VALUE");
      choice.options[parts[k].substr(0, eq)] = parts[k].substr(eq + 1);
    }
    const TextureFilterInfo& info = registry.get(choice.filter);
    resolve_options(info.name, info.options, choice.options);  // validates the names and choices
    out.push_back(std::move(choice));
  }
  return out;
}

TextureExperiment prepare_texture_experiment(const Scene& scene, int supersample) {
  TextureExperiment e;
  e.screen = build_screen_scene(scene);
  e.visible = run_visibility(VisibilityRegistry::instance().get("zbuffer"), {}, e.screen).frame;
  e.textures = make_scene_textures(scene);
  e.truth = supersampled_truth(scene, e.screen, e.visible, e.textures, supersample);
  return e;
}

TextureResult run_texture_choice(const Scene& scene, const TextureExperiment& e, const TextureChoice& choice,
                                 int repeat, Derivatives derivatives, int threads) {
  TextureResult r;
  r.choice = choice;
  std::vector<double> times;
  for (int k = 0; k < repeat; ++k) {
    r.frame = render_textured(scene, e.screen, e.visible, e.textures,
                              {choice.filter, choice.options, FilterChoice{}.fallback, derivatives, threads});
    times.push_back(r.frame.sample_ms);
  }
  r.time = summarize_times(times);
  r.error = image_error(r.frame.color, e.truth.color, e.truth.textured, e.truth.width, e.truth.height);
  const double samples = r.frame.counters.get("texture/samples");
  r.ns_per_sample = samples > 0 ? r.time.median_ms * 1e6 / samples : 0.0;
  return r;
}

TextureExperiment run_texture_experiment(const Scene& scene, const std::vector<TextureChoice>& choices,
                                         int supersample, int repeat, Derivatives derivatives) {
  TextureExperiment e = prepare_texture_experiment(scene, supersample);
  for (const TextureChoice& choice : choices) e.results.push_back(run_texture_choice(scene, e, choice, repeat, derivatives));
  return e;
}

}  // namespace cgw
