#include "measure/visibility_experiment.h"

#include <algorithm>

namespace cgw {
namespace {

bool declares(const VisibilityAlgorithmInfo& info, const std::string& option) {
  return std::any_of(info.options.begin(), info.options.end(),
                     [&](const OptionSpec& o) { return o.name == option; });
}

}  // namespace

std::vector<const VisibilityAlgorithmInfo*> select_visibility_algorithms(const std::string& list) {
  const VisibilityRegistry& registry = VisibilityRegistry::instance();
  std::vector<const VisibilityAlgorithmInfo*> out;
  if (list.empty() || list == "all") {
    for (const VisibilityAlgorithmInfo& info : registry.all()) out.push_back(&info);
    return out;
  }
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    if (comma > start) {
      const VisibilityAlgorithmInfo& info = registry.get(list.substr(start, comma - start));
      if (std::find(out.begin(), out.end(), &info) == out.end()) out.push_back(&info);
    }
    start = comma + 1;
  }
  if (out.empty()) throw UsageError("no algorithm named in '" + list + "'");
  return out;
}

VisibilityExperiment run_visibility_experiment(
    const ScreenScene& scene, const std::vector<const VisibilityAlgorithmInfo*>& algorithms,
    const OptionValues& given, int repeat) {
  for (const auto& [name, value] : given) {
    const bool used = std::any_of(algorithms.begin(), algorithms.end(),
                                  [&](const VisibilityAlgorithmInfo* a) { return declares(*a, name); });
    if (!used) throw UsageError("none of the chosen algorithms has an option --" + name);
  }
  VisibilityExperiment experiment;
  const VisibilityAlgorithmInfo& reference = VisibilityRegistry::instance().reference();
  experiment.reference_name = reference.name;
  for (const VisibilityAlgorithmInfo* info : algorithms) {
    OptionValues own;
    for (const auto& [name, value] : given) {
      if (declares(*info, name)) own[name] = value;
    }
    experiment.results.push_back({run_visibility(*info, own, scene, repeat), {}});
  }
  auto reference_result = std::find_if(
      experiment.results.begin(), experiment.results.end(),
      [&](const VisibilityResult& r) { return r.run.algorithm == reference.name; });
  experiment.reference = reference_result != experiment.results.end()
                             ? reference_result->run.frame
                             : run_visibility(reference, {}, scene, 1).frame;
  for (VisibilityResult& r : experiment.results) {
    r.error = compare_ids(r.run.frame, experiment.reference);
  }
  return experiment;
}

}  // namespace cgw
