// The one machinery every algorithm family (stage of a frame) is an instance of: a registry of
// Infos, each with at least
//   std::string name;                // registry key, as typed on the command line
//   std::string summary;             // one line for `list`
//   bool is_reference;               // the family's reference (at most one)
//   std::vector<OptionSpec> options; // described once, for the CLI, JSON and the GUI
// The CLI, `list --json`, the bench, the GUI and the tests iterate a registry; none of them lists
// algorithms by hand. Each family defines instance() once, in its registry.cpp, with one line
// per algorithm; peers outside core (GL) are added with add().
#pragma once

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/options.h"

namespace cgw {

template <class Info>
class Registry {
 public:
  // One per family, defined in the family's registry.cpp.
  static Registry& instance();

  // `noun` names a member in messages ("visibility algorithm", "texture filter"); `on_add` lets
  // a family give every member something shared (the visibility stage's `cull` option).
  explicit Registry(std::string noun, std::function<void(Info&)> on_add = {})
      : noun_(std::move(noun)), on_add_(std::move(on_add)) {}

  void add(Info info) {
    if (find(info.name) != nullptr)
      throw std::logic_error(noun_ + " registered twice: " + info.name);
    if (on_add_) on_add_(info);
    infos_.push_back(std::move(info));
  }
  const std::string& noun() const { return noun_; }
  const std::vector<Info>& all() const { return infos_; }
  const Info* find(std::string_view name) const {
    const auto it =
        std::find_if(infos_.begin(), infos_.end(), [&](const Info& i) { return i.name == name; });
    return it == infos_.end() ? nullptr : &*it;
  }
  // Throws UsageError naming the valid members.
  const Info& get(std::string_view name) const {
    if (const Info* info = find(name)) return *info;
    throw UsageError("unknown " + noun_ + " '" + std::string(name) +
                     "'; valid: " + join(names(), ", "));
  }
  // The member marked is_reference, or null (the texture family's truth is not a filter).
  const Info* find_reference() const {
    const auto it =
        std::find_if(infos_.begin(), infos_.end(), [](const Info& i) { return i.is_reference; });
    return it == infos_.end() ? nullptr : &*it;
  }
  const Info& reference() const {
    if (const Info* info = find_reference()) return *info;
    throw std::logic_error("no reference " + noun_ + " registered");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Info& info : infos_) out.push_back(info.name);
    return out;
  }

 private:
  std::string noun_;
  std::function<void(Info&)> on_add_;
  std::vector<Info> infos_;
};

}  // namespace cgw
