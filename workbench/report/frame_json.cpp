#include "report/frame_json.h"

#include <cmath>

namespace cgw {

nlohmann::ordered_json recipe_json(const Recipe& recipe) {
  nlohmann::ordered_json j;
  for (const StageDescription& d : frame_stages()) j[d.name] = recipe.get(d.stage);
  return j;
}

nlohmann::ordered_json frame_json(const Frame& frame, const FrameComparison* against,
                                  const std::string& reference_label) {
  nlohmann::ordered_json j;
  j["label"] = frame.recipe.label();
  j["recipe"] = recipe_json(frame.recipe);
  j["time_ms"] = {{"visibility", frame.visibility.time.median_ms},
                  {"surface", frame.surface_time.median_ms},
                  {"shading", frame.shading_time.median_ms},
                  {"transparency", frame.transparency_ms},
                  {"repeat", frame.shading_time.repeat}};
  nlohmann::ordered_json counters = nlohmann::ordered_json::object();
  for (const Counter& c : frame.counters.all()) counters[c.name] = c.value;
  j["counters"] = counters;
  if (against) {
    j["error"] = {{"reference", reference_label},
                  {"pixels", against->error.pixels},
                  {"rmse", against->error.rmse},
                  {"psnr_db", std::isfinite(against->error.psnr_db)
                                  ? nlohmann::ordered_json(against->error.psnr_db)
                                  : nlohmann::ordered_json(nullptr)},
                  {"max_error", against->error.max_error},
                  {"ssim", against->error.ssim},
                  {"within_one_step", against->error.within_one_step},
                  {"pixels_beyond_one_step", against->pixels_beyond_one_step}};
    if (against->shadow) {
      const ShadowComparison& s = *against->shadow;
      j["error"]["shadow"] = {
          {"compared", s.compared},       {"acne", s.acne},
          {"aliasing", s.aliasing},       {"leaks", s.leaks},
          {"acne_pixels", s.acne_pixels}, {"aliasing_pixels", s.aliasing_pixels},
          {"leak_pixels", s.leak_pixels}, {"mean_abs_difference", s.mean_abs_difference}};
    }
  }
  return j;
}

nlohmann::ordered_json frame_experiment_json(const Scene& scene, const FrameExperiment& e) {
  nlohmann::ordered_json j;
  j["scene"] = scene.source;
  j["vary"] = {{"stage", describe(e.variation.stage).name}, {"values", e.variation.values}};
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  for (const FrameResult& r : e.results)
    frames.push_back(frame_json(r.frame, &r.against_reference, r.reference_label));
  j["frames"] = frames;
  return j;
}

}  // namespace cgw
