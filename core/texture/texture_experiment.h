// A texture-filtering experiment on one scene, run the same way by the CLI, the bench and the
// tests:
//   1. view pipeline, then visibility (the z-buffer unless asked; every exact algorithm gives the
//   same ids),
//   2. the scene's textures made (files read, patterns generated),
//   3. the truth: the checker's closed form where it exists (checker_closed_form.h), the
//      supersampled truth elsewhere; both are kept, and how far the supersampled one is from
//      the closed form is measured,
//   4. each chosen filter over every textured pixel, `repeat` times (time: median of the
//      sampling loops), and its error against the truth.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "family/choice.h"
#include "measure/image_error.h"
#include "measure/timing.h"
#include "texture/supersampled_truth.h"

namespace cgw {

struct TextureChoice {
  std::string filter;    // registry name; empty: each polygon's scene choice
  OptionValues options;  // fixed by the choice
  std::string label;     // "trilinear" or "trilinear:mip-kernel=lanczos"
};

// "all" or a comma-separated list of NAME or NAME:OPTION=VALUE[:OPTION=VALUE], or "scene" (the
// polygons' own "filter" keys); options are checked here (UsageError).
std::vector<TextureChoice> parse_texture_choices(const std::string& list);

struct TextureResult {
  TextureChoice choice;
  TexturedFrame frame;
  TimingStats time;               // of the sampling loop
  ImageError error;               // against the truth, over the textured pixels
  ImageError error_supersampled;  // against the supersampled truth (the same as `error` without a
                                  // closed form)
  std::optional<ImageError>
      error_gaussian;  // against the Gaussian-weighted truth, when it was made
  double ns_per_sample = 0.0;
};

struct TextureExperiment {
  ScreenScene screen;
  VisibilityFrame visible;
  std::vector<Texture> textures;
  TexturedFrame truth;  // what the filters are measured against: closed form, else supersampled
  TexturedFrame supersampled;  // the supersampled truth at every textured pixel
  TexturedFrame closed_form;   // textured where the checker's closed form exists
  std::size_t closed_form_pixels = 0;
  ImageError supersampled_vs_closed_form;  // over the closed-form pixels (zero when there are none)
  // Optional: ewa's Gaussian weight (gauss-alpha 6) in place of the pixel's box, supersampled
  // (bilinear reconstruction), to show what a Gaussian filter is best at.
  std::optional<TexturedFrame> gaussian_truth;
  std::string truth_label()
      const;  // "closed-form checker", "supersampled 16x16", or both with counts
  std::vector<TextureResult> results;
};

// The visibility stage a texture experiment runs (step 1): any registered algorithm; the exact
// ones give the same ids, so the same texels.
inline const Choice kTextureVisibility{"zbuffer", {}, "zbuffer"};

// Steps 1 to 3: what every filter of the experiment shares (no results yet).
TextureExperiment prepare_texture_experiment(const Scene& scene,
                                             int supersample = kDefaultSupersample,
                                             bool with_gaussian_truth = false,
                                             const Choice& visibility = kTextureVisibility);
// Step 4 for one choice on a prepared experiment.
TextureResult run_texture_choice(const Scene& scene, const TextureExperiment& prepared,
                                 const TextureChoice& choice, int repeat = 1,
                                 Derivatives derivatives = Derivatives::analytic, int threads = 1);

// Steps 1 to 4.
TextureExperiment run_texture_experiment(const Scene& scene,
                                         const std::vector<TextureChoice>& choices,
                                         int supersample = kDefaultSupersample, int repeat = 1,
                                         Derivatives derivatives = Derivatives::analytic,
                                         bool with_gaussian_truth = false,
                                         const Choice& visibility = kTextureVisibility);

}  // namespace cgw
