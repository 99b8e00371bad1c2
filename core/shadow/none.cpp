// No shadows: S_i = 1 for every light a point faces (the illumination equation as chapter 9
// first writes it). The stage prepares nothing, so a frame without shadows costs what it did.
#include "shadow/shadow_method.h"

namespace cgw {

namespace {
class NoShadows final : public ShadowMethod {
 public:
  std::unique_ptr<PreparedShadows> prepare(const Scene&, const ScreenScene&,
                                           const Lighting&) const override {
    return nullptr;
  }
};
}  // namespace

ShadowInfo none_shadow_info() {
  ShadowInfo info;
  info.name = "none";
  info.summary = "no shadows: every light reaches every point that faces it";
  info.create = [](const OptionValues&) { return std::make_unique<NoShadows>(); };
  return info;
}

}  // namespace cgw
