#include "gui/pane_family.h"

#include <algorithm>

#include "gui/texture_family.h"
#include "gui/visibility_family.h"

namespace cgw::gui {

std::uint64_t new_scene_version() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

std::vector<std::string> PaneOutput::probe(int /*x*/, int /*y*/) const { return {}; }

std::shared_ptr<const PaneOutput> failed_output(const std::string& label, const std::string& message) {
  auto out = std::make_shared<PaneOutput>();
  out->label = label;
  out->failure = message.empty() ? "failed" : message;
  return out;
}

const std::vector<const PaneFamily*>& pane_families() {
  // One line per family.
  static const std::vector<const PaneFamily*> families = {&visibility_family(), &texture_family()};
  return families;
}

const PaneFamily* find_pane_family(std::string_view name) {
  for (const PaneFamily* f : pane_families()) {
    if (f->name() == name) return f;
  }
  return nullptr;
}

PaneSpec parse_pane_spec(const std::string& text) {
  PaneSpec spec;
  std::string rest = text;
  if (const auto slash = rest.find('/'); slash != std::string::npos) {
    const std::string family = rest.substr(0, slash);
    spec.family = find_pane_family(family);
    if (spec.family == nullptr) {
      std::vector<std::string> names;
      for (const PaneFamily* f : pane_families()) names.push_back(f->name());
      throw UsageError("pane '" + text + "': unknown family '" + family + "'; families: " +
                       join(names, ", "));
    }
    rest = rest.substr(slash + 1);
  } else {
    spec.family = pane_families().front();
  }
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = rest.find(':', start);
    parts.push_back(rest.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  spec.algorithm = parts.front();
  const std::vector<AlgorithmEntry> algorithms = spec.family->algorithms();
  const auto entry = std::find_if(algorithms.begin(), algorithms.end(),
                                  [&](const AlgorithmEntry& a) { return a.name == spec.algorithm; });
  if (entry == algorithms.end()) {
    std::vector<std::string> names;
    for (const AlgorithmEntry& a : algorithms) names.push_back(a.name);
    throw UsageError("pane '" + text + "': unknown " + spec.family->name() + " algorithm '" +
                     spec.algorithm + "'; valid: " + join(names, ", "));
  }
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const std::size_t eq = parts[k].find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError("pane '" + text + "': expected OPTION=VALUE, got '" + parts[k] + "'");
    }
    spec.options[parts[k].substr(0, eq)] = parts[k].substr(eq + 1);
  }
  spec.options = resolve_options(spec.algorithm, entry->options, spec.options);
  return spec;
}

std::string pane_label(const std::string& algorithm, const OptionValues& options,
                       const std::vector<OptionSpec>& specs) {
  std::string label = algorithm;
  for (const OptionSpec& s : specs) {
    const auto it = options.find(s.name);
    if (it != options.end() && it->second != s.default_value) label += ":" + s.name + "=" + it->second;
  }
  return label;
}

std::string short_label(const std::string& label) {
  std::string out;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = label.find(':', start);
    const std::string part = label.substr(start, colon - start);
    const std::size_t eq = part.find('=');
    out += (out.empty() ? "" : " ") + (eq == std::string::npos ? part : part.substr(eq + 1));
    if (colon == std::string::npos) return out;
    start = colon + 1;
  }
}

}  // namespace cgw::gui
