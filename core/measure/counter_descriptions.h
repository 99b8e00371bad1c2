// What every counter means: one table, read wherever a counter is shown. The window's tooltips,
// `workbench list --json` ("counters") and the counter table of docs/stats-format.md all come
// from it, and a test runs every registered algorithm of every family and fails on a counter it
// sets that the table does not describe, or describes as kept by someone else.
//
// A name is a counter's stable name ("visibility/fragments") or a pattern for a family of them:
// "{a,b,c}" stands for one of the words a, b, c and "<n>" for a whole number
// ("visibility/windows_by_rule/{empty,pixel}", "visibility/windows/level_<n>").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cgw {

// Who sets a counter: a family (a stage's registry, or "texture truth", "window" for the
// window's panes, "bench" for `workbench bench`'s rows) and the members of it that do; none
// listed means every member.
struct CounterKeeper {
  std::string_view family;
  std::vector<std::string_view> algorithms;
};

struct CounterDescription {
  std::string_view name;     // stable name or pattern (above)
  std::string_view unit;     // count, pixels, bytes, ms, ns, mean, ratio, dB, index
  std::string_view meaning;  // what it counts, in one sentence or two
  std::vector<CounterKeeper> kept_by;
};

// In display order: visibility's shared counters, then each family's, as the docs list them.
const std::vector<CounterDescription>& counter_descriptions();

// The description whose name or pattern matches `name`; null when there is none.
const CounterDescription* describe_counter(std::string_view name);

// Does a stable name match a description's name or pattern?
bool counter_name_matches(std::string_view pattern, std::string_view name);

// Does the description list (family, algorithm) among its keepers (or every member of family)?
bool is_kept_by(const CounterDescription& d, std::string_view family, std::string_view algorithm);

// "visibility: zbuffer, painter; bench: texture", "shading: all".
std::string kept_by_text(const CounterDescription& d);

// Unit, meaning and keepers in a few lines, for a tooltip.
std::string counter_help_text(const CounterDescription& d);

// The Markdown table of docs/stats-format.md, a line each: header, rule, one row per counter.
std::vector<std::string> counter_table_markdown();

}  // namespace cgw
