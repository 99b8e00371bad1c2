// Command-line arguments of one sub-command: `--name value` options and `--name` flags.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/options.h"

namespace cgw::cli {

struct FlagSpec {
  std::string name;   // without "--"
  std::string value;  // metavariable for the help text; empty for a flag without value
  std::string help;
  bool writes = false;  // the value is a file this command writes (refused when it is an input)
};

struct CommandSpec {
  std::string name;
  std::string summary;
  std::string usage;  // e.g. "--scene F --algo NAME --out color.png"
  std::vector<FlagSpec> flags;
  bool takes_algorithm_options = false;  // accepts every registered algorithm's options too
};

class Args {
 public:
  // Parses argv after the sub-command name. Throws UsageError for unknown flags, missing
  // values or repeated flags.
  Args(const CommandSpec& spec, const std::vector<std::string>& argv);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  std::string require(const std::string& name) const;  // UsageError when missing
  // Numbers are read by common/number_text.h: decimal, finite, in range, else UsageError.
  int get_int(const std::string& name, int fallback, int min_value, int max_value) const;
  double get_number(const std::string& name, double fallback, double min_value,
                    double max_value) const;
  // "a,b,c" -> {"a","b","c"}; empty when the flag is absent, UsageError when it names nothing.
  std::vector<std::string> get_list(const std::string& name) const;
  // UsageError when a `writes` flag names a file already read as an input (io/file_guard.h):
  // called once the inputs are read, before anything is written.
  void check_outputs() const;
  // The algorithm options given (those not in the command's own flags).
  const OptionValues& algorithm_options() const { return algorithm_options_; }

 private:
  const CommandSpec& spec_;
  std::map<std::string, std::string> values_;
  OptionValues algorithm_options_;
};

std::string help_text(const CommandSpec& spec);

// "640x480" -> (640, 480), each side in [1, SceneLimits::max_image_side]. Throws UsageError
// naming `what`.
std::pair<int, int> parse_size(const std::string& text, const std::string& what = "--size");
// "AxB" with both in [lo, hi] (a pixel: "--probe 250x120").
std::pair<int, int> parse_pair(const std::string& text, const std::string& what, int lo, int hi);

// "a,b,c" -> {"a","b","c"}
std::vector<std::string> split_list(const std::string& text);

}  // namespace cgw::cli
