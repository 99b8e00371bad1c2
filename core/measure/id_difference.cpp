#include "measure/id_difference.h"

#include <stdexcept>

namespace cgw {

IdDifference compare_ids(const VisibilityFrame& result, const VisibilityFrame& reference) {
  if (result.width != reference.width || result.height != reference.height) {
    throw std::invalid_argument("compare_ids: frames differ in size");
  }
  IdDifference d;
  d.mask.assign(result.pixel_count(), 0);
  for (std::size_t k = 0; k < result.pixel_count(); ++k) {
    if (result.ids[k] != reference.ids[k]) {
      d.mask[k] = 1;
      ++d.pixels_differing;
    }
  }
  d.fraction = result.pixel_count() > 0 ? static_cast<double>(d.pixels_differing) /
                                              static_cast<double>(result.pixel_count())
                                        : 0.0;
  return d;
}

}  // namespace cgw
