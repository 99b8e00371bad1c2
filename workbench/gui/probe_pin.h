// Which pixel the probe describes: the one under the mouse, unless a click pinned one, so that a
// pixel's ray tree or lighting can be read (and scrolled) while the mouse moves on. Clicking the
// pinned pixel again lets it go; clicking another moves the pin there.
#pragma once

#include <optional>
#include <utility>

namespace cgw::gui {

class ProbePin {
 public:
  using Pixel = std::pair<int, int>;
  void click(Pixel pixel) {
    if (pinned_ == pixel) {
      pinned_.reset();
    } else {
      pinned_ = pixel;
    }
  }
  // The pixel to describe this frame, given the one under the mouse ((-1, -1): none).
  Pixel probed(Pixel hovered) const { return pinned_ ? *pinned_ : hovered; }
  const std::optional<Pixel>& pinned() const { return pinned_; }

 private:
  std::optional<Pixel> pinned_;
};

}  // namespace cgw::gui
