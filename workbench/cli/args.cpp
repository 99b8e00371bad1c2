#include "cli/args.h"

#include <algorithm>
#include <set>

#include "common/number_text.h"
#include "family/choice.h"
#include "io/file_guard.h"
#include "scene/scene_loader.h"
#include "visibility/registry.h"

namespace cgw::cli {
namespace {

const FlagSpec* find_flag(const CommandSpec& spec, const std::string& name) {
  for (const FlagSpec& f : spec.flags) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::set<std::string> algorithm_option_names() {
  std::set<std::string> names = {"cull"};  // the cull stage ahead of visibility, as --cull
  for (const auto& info : VisibilityRegistry::instance().all()) {
    for (const OptionSpec& o : info.options) names.insert(o.name);
  }
  return names;
}

}  // namespace

Args::Args(const CommandSpec& spec, const std::vector<std::string>& argv) : spec_(spec) {
  const std::set<std::string> option_names =
      spec.takes_algorithm_options ? algorithm_option_names() : std::set<std::string>{};
  for (std::size_t k = 0; k < argv.size(); ++k) {
    const std::string& arg = argv[k];
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      throw UsageError("unexpected argument '" + arg + "' (see workbench " + spec.name +
                       " --help)");
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name.resize(eq);
    }
    const FlagSpec* flag = find_flag(spec, name);
    const bool is_option = flag == nullptr && option_names.count(name) > 0;
    if (flag == nullptr && !is_option) {
      throw UsageError("unknown option --" + name + " for 'workbench " + spec.name +
                       "' (see workbench " + spec.name + " --help)");
    }
    std::string value;
    const bool wants_value = is_option || !flag->value.empty();
    if (wants_value) {
      if (inline_value) {
        value = *inline_value;
      } else if (k + 1 < argv.size()) {
        value = argv[++k];
      } else {
        throw UsageError("--" + name + " needs a value");
      }
    } else if (inline_value) {
      throw UsageError("--" + name + " takes no value");
    }
    // No flag of any command means something by an empty value ("--algo ''" is not "all").
    if (wants_value && value.empty())
      throw UsageError("--" + name + " needs a value, got an empty one");
    auto& target = is_option ? algorithm_options_ : values_;
    if (target.count(name) > 0) throw UsageError("--" + name + " given twice");
    target[name] = value;
  }
}

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::require(const std::string& name) const {
  if (auto v = get(name)) return *v;
  throw UsageError("workbench " + spec_.name + " needs --" + name + " (see --help)");
}

int Args::get_int(const std::string& name, int fallback, int min_value, int max_value) const {
  auto v = get(name);
  if (!v) return fallback;
  return static_cast<int>(parse_whole_number(*v, "--" + name, min_value, max_value));
}

double Args::get_number(const std::string& name, double fallback, double min_value,
                        double max_value) const {
  auto v = get(name);
  if (!v) return fallback;
  return parse_real_number(*v, "--" + name, min_value, max_value);
}

std::vector<std::string> Args::get_list(const std::string& name) const {
  const std::optional<std::string> v = get(name);
  if (!v) return {};
  std::vector<std::string> items = split_list(*v);
  if (items.empty()) throw UsageError("--" + name + " " + *v + ": expected a comma-separated list");
  return items;
}

void Args::check_outputs() const {
  for (const FlagSpec& f : spec_.flags) {
    if (auto v = get(f.name); v && f.writes) check_output_path(*v);
  }
}

std::string help_text(const CommandSpec& spec) {
  std::string out =
      "usage: workbench " + spec.name + " " + spec.usage + "\n\n" + spec.summary + "\n\n";
  std::size_t width = 0;
  auto left = [](const FlagSpec& f) {
    return "--" + f.name + (f.value.empty() ? "" : " " + f.value);
  };
  for (const FlagSpec& f : spec.flags) width = std::max(width, left(f).size());
  for (const FlagSpec& f : spec.flags) {
    const std::string l = left(f);
    out += "  " + l + std::string(width - l.size() + 2, ' ') + f.help + "\n";
  }
  if (spec.takes_algorithm_options) {
    out += "\nAlgorithm options (see `workbench list`) are accepted as --NAME VALUE.\n";
  }
  return out;
}

namespace {
std::pair<int, int> parse_named_pair(const std::string& text, const std::string& what, int lo,
                                     int hi, const std::string& first, const std::string& second) {
  const auto x = text.find('x');
  if (x == std::string::npos) {
    throw UsageError(what + " " + text + ": expected " + first + "x" + second + ", e.g. 640x480");
  }
  return {static_cast<int>(parse_whole_number(text.substr(0, x), what + " " + first, lo, hi)),
          static_cast<int>(parse_whole_number(text.substr(x + 1), what + " " + second, lo, hi))};
}
}  // namespace

std::pair<int, int> parse_pair(const std::string& text, const std::string& what, int lo, int hi) {
  return parse_named_pair(text, what, lo, hi, "X", "Y");
}

std::pair<int, int> parse_size(const std::string& text, const std::string& what) {
  return parse_named_pair(text, what, 1, SceneLimits{}.max_image_side, "width", "height");
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  for (std::string& item : cgw::split_list(text, ',')) {
    if (!item.empty()) out.push_back(std::move(item));
  }
  return out;
}

}  // namespace cgw::cli
