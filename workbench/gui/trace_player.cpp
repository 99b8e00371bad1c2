#include "gui/trace_player.h"

#include <algorithm>
#include <cmath>

namespace cgw::gui {

void TracePlayer::reset(std::size_t steps) {
  steps_ = steps;
  step_ = 0;
  carry_ = 0.0;
  playing_ = false;
}

void TracePlayer::set_step(std::size_t step) {
  step_ = steps_ == 0 ? 0 : std::min(step, steps_ - 1);
  carry_ = 0.0;
}

void TracePlayer::advance(double seconds) {
  if (!playing_ || steps_ == 0) return;
  carry_ += std::max(seconds, 0.0) * steps_per_second;
  const double whole = std::floor(carry_);
  carry_ -= whole;
  const std::size_t last = steps_ - 1;
  const double room = static_cast<double>(last - step_);
  if (whole >= room) {
    step_ = last;
    playing_ = false;
  } else {
    step_ += static_cast<std::size_t>(whole);
  }
}

}  // namespace cgw::gui
