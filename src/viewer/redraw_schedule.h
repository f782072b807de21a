// When the viewer draws (docs/viewer.md, "When the viewer draws"): only when something changed.
// A change (an input event, a file or shader saved, the window resized or exposed, a file
// opened) is drawn at once, and then for a short settle time, since ImGui lays out a new window,
// a hover or a tooltip over the frames that follow the input. After it the viewer rests: it
// sleeps in the window system's wait until the next event, waking only to look at the watched
// files, or at a time the UI asked for (a text field's caret). Continuous mode
// (--benchmark-frames) draws every frame.
#pragma once

#include <chrono>
#include <optional>

namespace phong {

class RedrawSchedule {
 public:
  using Clock = std::chrono::steady_clock;

  // After a change, frames are drawn for at least this long, and at least kSettleFrames of them.
  static constexpr std::chrono::milliseconds kSettleTime{300};
  static constexpr int kSettleFrames = 3;
  // The longest sleep while resting: how often the watched files are looked at.
  static constexpr std::chrono::milliseconds kPollPeriod{100};

  void setContinuous(bool continuous) { continuous_ = continuous; }
  // Something the window shows changed at `now`: draw it, then settle.
  void changed(Clock::time_point now);
  // Draw once more at `when` (a caret's blink), without settling.
  void requestAt(Clock::time_point when);

  bool shouldDraw(Clock::time_point now) const;
  // A frame was drawn at `now`.
  void drawn(Clock::time_point now);
  // Not drawing: how long the loop may sleep before it looks again (0 while drawing).
  double waitSeconds(Clock::time_point now) const;
  // Resting since (the end of the last settle), or nothing while drawing.
  std::optional<Clock::time_point> restingSince(Clock::time_point now) const;

 private:
  bool continuous_ = false;
  Clock::time_point settle_until_{};
  int settle_frames_left_ = 1;  // the first frame is drawn whatever happens
  std::optional<Clock::time_point> requested_;
};

}  // namespace phong
