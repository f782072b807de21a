#include "viewer/redraw_schedule.h"

#include <algorithm>

namespace phong {

void RedrawSchedule::changed(Clock::time_point now) {
  settle_until_ = std::max(settle_until_, now + kSettleTime);
  settle_frames_left_ = std::max(settle_frames_left_, kSettleFrames);
}

void RedrawSchedule::requestAt(Clock::time_point when) {
  requested_ = requested_ ? std::min(*requested_, when) : when;
}

bool RedrawSchedule::shouldDraw(Clock::time_point now) const {
  return continuous_ || settle_frames_left_ > 0 || now < settle_until_ ||
         (requested_ && now >= *requested_);
}

void RedrawSchedule::drawn(Clock::time_point now) {
  settle_frames_left_ = std::max(0, settle_frames_left_ - 1);
  if (requested_ && now >= *requested_) requested_.reset();
}

double RedrawSchedule::waitSeconds(Clock::time_point now) const {
  if (shouldDraw(now)) return 0.0;
  Clock::duration wait = kPollPeriod;
  if (requested_) wait = std::min(wait, *requested_ - now);
  return std::max(0.0, std::chrono::duration<double>(wait).count());
}

std::optional<RedrawSchedule::Clock::time_point> RedrawSchedule::restingSince(
    Clock::time_point now) const {
  if (shouldDraw(now)) return std::nullopt;
  return settle_until_;
}

}  // namespace phong
