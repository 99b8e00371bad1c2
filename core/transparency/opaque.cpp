// Opaque: transmission ignored, the nearest surface alone, as every frame was before the
// transparency stage (and as a z-buffer without blending draws); with alpha-test, the nearest
// fragment that alpha testing keeps.
#include "transparency/transparency_method.h"

namespace cgw {

TransparencyInfo opaque_transparency_info() {
  TransparencyInfo info;
  info.name = "opaque";
  info.summary =
      "transmission ignored: the nearest surface alone (with alpha-test: the nearest not cut away)";
  info.options = {alpha_test_option()};
  info.create = [](const OptionValues& o) {
    TransparencySettings s;
    s.alpha_cutoff = number_option("opaque", o, "alpha-test", 0.0, 1.0);
    return s;
  };
  return info;
}

}  // namespace cgw
