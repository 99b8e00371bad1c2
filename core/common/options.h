// Options of an algorithm, described once (name, help, default, allowed values) so the CLI
// flags, `list --json`, the stats dump and the GUI widgets are all generated from one place.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgw {

struct OptionSpec {
  std::string name;  // as on the command line, without "--"
  std::string help;
  std::string default_value;
  std::vector<std::string> choices;  // empty: any value; otherwise the allowed values
};

using OptionValues = std::map<std::string, std::string>;

// Bad command-line input (unknown algorithm, option or value). The message says what is valid.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks `given` against `specs` for algorithm `owner` and fills in defaults.
// Unknown names and values outside `choices` throw UsageError listing what is valid.
OptionValues resolve_options(const std::string& owner, const std::vector<OptionSpec>& specs,
                             const OptionValues& given);

// A numeric option's value in [lo, hi]; a UsageError naming the owner, the option and the
// range otherwise. Every algorithm of every family reads its numbers through these two.
double number_option(const std::string& owner, const OptionValues& values, const std::string& name,
                     double lo, double hi);
std::int64_t whole_number_option(const std::string& owner, const OptionValues& values,
                                 const std::string& name, std::int64_t lo, std::int64_t hi);

std::string join(const std::vector<std::string>& items, const std::string& separator);

}  // namespace cgw
