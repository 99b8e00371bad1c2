#include "common/options.h"

#include <algorithm>

#include "common/number_text.h"

namespace cgw {

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k > 0) out += separator;
    out += items[k];
  }
  return out;
}

OptionValues resolve_options(const std::string& owner, const std::vector<OptionSpec>& specs,
                             const OptionValues& given) {
  OptionValues out;
  for (const OptionSpec& spec : specs) out[spec.name] = spec.default_value;
  for (const auto& [name, value] : given) {
    // (A structured binding captured by a lambda is C++20 that clang 14, the fuzz build's
    // compiler, does not take: compare against a plain reference.)
    const std::string& wanted = name;
    auto spec = std::find_if(specs.begin(), specs.end(),
                             [&](const OptionSpec& s) { return s.name == wanted; });
    if (spec == specs.end()) {
      std::vector<std::string> names;
      for (const OptionSpec& s : specs) names.push_back("--" + s.name);
      throw UsageError(
          "algorithm '" + owner + "' has no option --" + name +
          (names.empty() ? " (it takes none)" : "; its options: " + join(names, ", ")));
    }
    if (!spec->choices.empty() &&
        std::find(spec->choices.begin(), spec->choices.end(), value) == spec->choices.end()) {
      throw UsageError("--" + name + " " + value + ": not a valid value for '" + owner +
                       "'; valid: " + join(spec->choices, ", "));
    }
    out[name] = value;
  }
  return out;
}

double number_option(const std::string& owner, const OptionValues& values, const std::string& name,
                     double lo, double hi) {
  return parse_real_number(values.at(name), owner + ": --" + name, lo, hi);
}

std::int64_t whole_number_option(const std::string& owner, const OptionValues& values,
                                 const std::string& name, std::int64_t lo, std::int64_t hi) {
  return parse_whole_number(values.at(name), owner + ": --" + name, lo, hi);
}

}  // namespace cgw
