#include "family/choice.h"

#include <algorithm>

namespace cgw {

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

Choice parse_choice_text(const std::string& text) {
  const std::vector<std::string> parts = split_list(text, ':');
  Choice choice{parts[0], {}, text};
  if (choice.name.empty()) throw UsageError("'" + text + "': expected NAME or NAME:OPTION=VALUE");
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const auto eq = parts[k].find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError("'" + text + "': expected NAME:OPTION=VALUE, got '" + parts[k] + "'");
    }
    choice.options[parts[k].substr(0, eq)] = parts[k].substr(eq + 1);
  }
  return choice;
}

}  // namespace cgw
