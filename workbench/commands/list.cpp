#include <iostream>

#include "commands/commands.h"
#include "visibility/registry.h"

namespace cgw::cli {
namespace {

nlohmann::ordered_json registry_json() {
  nlohmann::ordered_json families = nlohmann::ordered_json::array();
  nlohmann::ordered_json algorithms = nlohmann::ordered_json::array();
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    nlohmann::ordered_json options = nlohmann::ordered_json::array();
    for (const OptionSpec& o : info.options) {
      options.push_back({{"name", o.name}, {"help", o.help}, {"default", o.default_value},
                         {"choices", o.choices}});
    }
    algorithms.push_back({{"name", info.name}, {"summary", info.summary},
                          {"reference", info.is_reference}, {"options", options}});
  }
  families.push_back({{"family", "visibility"}, {"algorithms", algorithms}});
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
    for (const OptionSpec& o : info.options) {
      std::cout << "      --" << o.name << " " << (o.choices.empty() ? "VALUE" : join(o.choices, "|"))
                << "  (default " << o.default_value << ") " << o.help << "\n";
    }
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
