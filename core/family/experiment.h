// The one experiment runner every family's experiment is an instance of: several variants of one
// stage run the same way, each measured against its reference, each reference made once.
//   1. run: every variant, in the order asked for (timed by the family's own run),
//   2. reference_key: which reference a variant is measured against (the visibility family has
//      one, raycast or its stand-in; the texture family its truth; a frame the recipe of its
//      reference_recipe(), which differs between variants of some stages),
//   3. make_reference: the reference for a key, made once; it sees every result, so that a
//      variant that is its own reference is reused instead of run again,
//   4. measure: each result against its reference.
// The visibility experiment (measure/visibility_experiment.h), the texture experiment
// (texture/texture_experiment.h) and the frame experiment (frame/render_frame.h) are its callers.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cgw {

template <class Variant, class Result, class Reference>
struct ExperimentSteps {
  std::function<Result(const Variant&)> run;
  std::function<std::string(const Variant&, const Result&)> reference_key;
  std::function<Reference(const std::string& key, const std::vector<Result>& results)>
      make_reference;
  std::function<void(Result&, const Reference&)> measure;
};

template <class Result, class Reference>
struct ExperimentOutcome {
  std::vector<Result> results;              // in the order of the variants
  std::vector<std::string> reference_keys;  // each result's
  std::vector<std::string> key_order;       // the keys in order of first use
  std::map<std::string, Reference> references;
  const Reference& reference_of(std::size_t result) const {
    return references.at(reference_keys[result]);
  }
};

template <class Variant, class Result, class Reference>
ExperimentOutcome<Result, Reference> run_experiment(
    const std::vector<Variant>& variants,
    const ExperimentSteps<Variant, Result, Reference>& steps) {
  ExperimentOutcome<Result, Reference> out;
  for (const Variant& v : variants) out.results.push_back(steps.run(v));
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const std::string key = steps.reference_key(variants[k], out.results[k]);
    out.reference_keys.push_back(key);
    if (!out.references.count(key)) {
      out.references.emplace(key, steps.make_reference(key, out.results));
      out.key_order.push_back(key);
    }
  }
  for (std::size_t k = 0; k < variants.size(); ++k)
    steps.measure(out.results[k], out.reference_of(k));
  return out;
}

}  // namespace cgw
