// Step-through of a recorded trace: a position, play/pause and a speed. The player only counts
// steps; draw_trace() (pane_output.h) draws what step k looks like.
#pragma once

#include <cstddef>

namespace cgw::gui {

class TracePlayer {
 public:
  static constexpr double kDefaultStepsPerSecond = 30.0;

  // A new trace: back to its first step, paused.
  void reset(std::size_t steps);
  void set_step(std::size_t step);
  void play() { playing_ = steps_ > 0; }
  void pause() { playing_ = false; }
  // While playing, moves on by steps_per_second * seconds (fractions carry over); pauses on the
  // last step.
  void advance(double seconds);

  std::size_t step() const { return step_; }
  std::size_t steps() const { return steps_; }
  bool playing() const { return playing_; }
  double steps_per_second = kDefaultStepsPerSecond;

 private:
  std::size_t steps_ = 0;
  std::size_t step_ = 0;
  double carry_ = 0.0;
  bool playing_ = false;
};

}  // namespace cgw::gui
