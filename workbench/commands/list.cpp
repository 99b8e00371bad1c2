#include <iostream>

#include "commands/commands.h"
#include "texture/registry.h"
#include "visibility/registry.h"

namespace cgw::cli {
namespace {

nlohmann::ordered_json options_json(const std::vector<OptionSpec>& specs) {
  nlohmann::ordered_json options = nlohmann::ordered_json::array();
  for (const OptionSpec& o : specs) {
    options.push_back({{"name", o.name}, {"help", o.help}, {"default", o.default_value}, {"choices", o.choices}});
  }
  return options;
}

void print_options(const std::vector<OptionSpec>& specs) {
  for (const OptionSpec& o : specs) {
    std::cout << "      --" << o.name << " " << (o.choices.empty() ? "VALUE" : join(o.choices, "|"))
              << "  (default " << o.default_value << ") " << o.help << "\n";
  }
}

nlohmann::ordered_json registry_json() {
  nlohmann::ordered_json families = nlohmann::ordered_json::array();
  nlohmann::ordered_json algorithms = nlohmann::ordered_json::array();
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    algorithms.push_back({{"name", info.name}, {"summary", info.summary},
                          {"reference", info.is_reference}, {"options", options_json(info.options)}});
  }
  families.push_back({{"family", "visibility"}, {"algorithms", algorithms}});
  nlohmann::ordered_json filters = nlohmann::ordered_json::array();
  for (const TextureFilterInfo& info : TextureFilterRegistry::instance().all()) {
    filters.push_back({{"name", info.name}, {"summary", info.summary}, {"options", options_json(info.options)}});
  }
  families.push_back({{"family", "texture"}, {"algorithms", filters}});
  return {{"families", families}};
}

int run_list(const Args& args) {
  if (args.has("json")) {
    std::cout << registry_json().dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "visibility:\n";
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    std::cout << "  " << info.name << (info.is_reference ? " (reference)" : "") << "\n      "
              << info.summary << "\n";
    print_options(info.options);
  }
  std::cout << "texture (filters; options as NAME:OPTION=VALUE in `texture --filter`):\n";
  for (const TextureFilterInfo& info : TextureFilterRegistry::instance().all()) {
    std::cout << "  " << info.name << "\n      " << info.summary << "\n";
    print_options(info.options);
  }
  return kExitOk;
}

}  // namespace

Command list_command() {
  return {{"list", "List the algorithm families, their algorithms and the options of each.",
           "[--json]", {{"json", "", "print as JSON"}}, false},
          run_list};
}

}  // namespace cgw::cli
