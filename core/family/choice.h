// The one `NAME:option=value` parser of every family: "zbuffer:depth-format=fixed16",
// "trilinear:mip-kernel=lanczos", "blinn". A choice names a registered algorithm and fixes some
// of its options, so that variants of one algorithm can stand side by side.
#pragma once

#include <string>
#include <vector>

#include "common/options.h"
#include "family/registry.h"

namespace cgw {

struct Choice {
  std::string name;      // registry key
  OptionValues options;  // fixed by the choice (not completed with defaults)
  std::string label;     // the text that named it
};

// Syntax only: "NAME[:OPTION=VALUE...]"; a part without '=' is a UsageError.
Choice parse_choice_text(const std::string& text);
std::vector<std::string> split_list(const std::string& text, char separator);

// One choice, its name and options checked against `registry` (UsageError listing what is valid).
template <class Info>
Choice parse_choice(const Registry<Info>& registry, const std::string& text) {
  Choice choice = parse_choice_text(text);
  const Info& info = registry.get(choice.name);
  resolve_options(info.name, info.options, choice.options);  // validates names and values
  return choice;
}

// A comma-separated list of choices; "all" (or an empty list) is every registered member, once,
// in registry order; a repeated label is kept once.
template <class Info>
std::vector<Choice> parse_choices(const Registry<Info>& registry, const std::string& list) {
  std::vector<Choice> out;
  const auto listed = [&](const std::string& label) {
    for (const Choice& c : out) {
      if (c.label == label) return true;
    }
    return false;
  };
  for (const std::string& item : split_list(list.empty() ? "all" : list, ',')) {
    if (item.empty()) continue;
    if (item == "all") {
      for (const Info& info : registry.all()) {
        if (!listed(info.name)) out.push_back({info.name, {}, info.name});
      }
      continue;
    }
    Choice choice = parse_choice(registry, item);
    if (!listed(choice.label)) out.push_back(std::move(choice));
  }
  if (out.empty()) throw UsageError("no " + registry.noun() + " named in '" + list + "'");
  return out;
}

}  // namespace cgw
