// Opaque: transmission ignored, the nearest surface alone, as every frame was before the
// transparency stage (and as a z-buffer without blending draws).
#include "transparency/transparency_method.h"

namespace cgw {

TransparencyInfo opaque_transparency_info() {
  TransparencyInfo info;
  info.name = "opaque";
  info.summary = "transmission ignored: the nearest surface alone";
  info.create = [](const OptionValues&) { return TransparencySettings{}; };
  return info;
}

}  // namespace cgw
