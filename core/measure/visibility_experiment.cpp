#include "measure/visibility_experiment.h"

#include <algorithm>

#include "family/choice.h"
#include "family/experiment.h"
#include "pipeline/backface_cull.h"

namespace cgw {
namespace {

bool declares(const VisibilityAlgorithmInfo& info, const std::string& option) {
  return std::any_of(info.options.begin(), info.options.end(),
                     [&](const OptionSpec& o) { return o.name == option; });
}

}  // namespace

std::vector<VisibilityChoice> parse_visibility_choices(const std::string& list) {
  const VisibilityRegistry& registry = VisibilityRegistry::instance();
  std::vector<VisibilityChoice> out;
  const auto add = [&](VisibilityChoice choice) {
    for (const VisibilityChoice& c : out) {
      if (c.label == choice.label) return;  // a repeated label is kept once
    }
    out.push_back(std::move(choice));
  };
  for (const std::string& item : split_list(list.empty() ? "all" : list, ',')) {
    if (item.empty()) continue;
    if (item == "all") {
      for (const VisibilityAlgorithmInfo& info : registry.all()) add({&info, {}, info.name});
      continue;
    }
    std::string cull;
    Choice c = parse_visibility_choice(item, cull);
    add({&registry.get(c.name), std::move(c.options), item, std::move(cull)});
  }
  if (out.empty()) throw UsageError("no " + registry.noun() + " named in '" + list + "'");
  return out;
}

std::vector<const VisibilityAlgorithmInfo*> select_visibility_algorithms(const std::string& list) {
  std::vector<const VisibilityAlgorithmInfo*> out;
  for (const VisibilityChoice& c : parse_visibility_choices(list)) {
    if (std::find(out.begin(), out.end(), c.info) == out.end()) out.push_back(c.info);
  }
  return out;
}

std::string label_to_file_stem(const std::string& label) {
  std::string stem = label;
  for (char& ch : stem) {
    if (ch == ':') ch = '_';
    if (ch == '=' || ch == '/' || ch == ' ') ch = '-';
  }
  return stem;
}

VisibilityExperiment run_visibility_experiment(
    const ScreenScene& scene, const std::vector<const VisibilityAlgorithmInfo*>& algorithms,
    const OptionValues& given, int repeat) {
  std::vector<VisibilityChoice> choices;
  for (const VisibilityAlgorithmInfo* info : algorithms) choices.push_back({info, {}, info->name});
  return run_visibility_experiment(scene, choices, given, repeat);
}

VisibilityExperiment run_visibility_experiment(const ScreenScene& scene,
                                               const std::vector<VisibilityChoice>& choices,
                                               const OptionValues& given, int repeat) {
  // --cull is the cull stage for every choice that names none.
  OptionValues shared = given;
  const std::string shared_cull = take_cull_stage(shared);
  for (const auto& [name, value] : shared) {
    const bool used = std::any_of(choices.begin(), choices.end(), [&](const VisibilityChoice& c) {
      return declares(*c.info, name);
    });
    if (!used) throw UsageError("none of the chosen algorithms has an option --" + name);
  }
  struct Reference {
    std::string name;
    VisibilityFrame frame;
  };
  const VisibilityAlgorithmInfo& reference = VisibilityRegistry::instance().reference();
  ExperimentSteps<VisibilityChoice, VisibilityResult, Reference> steps;
  steps.run = [&](const VisibilityChoice& choice) {
    OptionValues own;
    for (const auto& [name, value] : shared) {
      if (declares(*choice.info, name)) own[name] = value;
    }
    for (const auto& [name, value] : choice.options) own[name] = value;
    const std::string& cull = choice.cull != "none" ? choice.cull : shared_cull;
    VisibilityResult result{run_visibility(*choice.info, own, scene, repeat, nullptr, cull), {}};
    result.run.label = choice.label;
    return result;
  };
  // One reference for all: the family's.
  steps.reference_key = [&](const VisibilityChoice&, const VisibilityResult&) {
    return reference.name;
  };
  steps.make_reference = [&](const std::string&, const std::vector<VisibilityResult>& results) {
    // The reference is the truth: a result counts as the reference only if it ran with the
    // defaults (a culled or otherwise varied raycast is just another result).
    auto ran_with_defaults = [&](const VisibilityResult& r, const VisibilityAlgorithmInfo& info) {
      return r.run.algorithm == info.name && r.run.cull == "none" &&
             r.run.options == resolve_options(info.name, info.options, {});
    };
    const auto reference_result =
        std::find_if(results.begin(), results.end(),
                     [&](const VisibilityResult& r) { return ran_with_defaults(r, reference); });
    if (reference_result != results.end())
      return Reference{reference.name, reference_result->run.frame};
    // On large scenes brute force takes minutes; raycast-kdtree gives the same id buffer (it is
    // exact and tested to match everywhere), so it stands in, and the name says so.
    if (const VisibilityAlgorithmInfo* stand_in =
            VisibilityRegistry::instance().find(kReferenceStandIn)) {
      const auto ran = std::find_if(results.begin(), results.end(), [&](const VisibilityResult& r) {
        return ran_with_defaults(r, *stand_in);
      });
      if (ran != results.end() || scene.polygons.size() > kBruteForceReferenceLimit) {
        return Reference{
            std::string(kReferenceStandIn) + " (standing in for " + reference.name + ")",
            ran != results.end() ? ran->run.frame : run_visibility(*stand_in, {}, scene, 1).frame};
      }
    }
    return Reference{
        reference.name,
        run_visibility(reference, resolve_options(reference.name, reference.options, {}), scene, 1)
            .frame};
  };
  steps.measure = [](VisibilityResult& r, const Reference& ref) {
    r.error = compare_ids(r.run.frame, ref.frame);
  };
  auto outcome = run_experiment(choices, steps);
  VisibilityExperiment experiment;
  experiment.results = std::move(outcome.results);
  if (!outcome.key_order.empty()) {
    Reference& ref = outcome.references.at(outcome.key_order.front());
    experiment.reference_name = std::move(ref.name);
    experiment.reference = std::move(ref.frame);
  } else {
    experiment.reference_name = reference.name;
  }
  return experiment;
}

}  // namespace cgw
