// When the viewer draws (viewer/redraw_schedule.h): a change is drawn and settles, then the
// viewer rests; continuous mode always draws; a requested time draws once.
#include "viewer/redraw_schedule.h"

#include <gtest/gtest.h>

namespace phong {
namespace {

using Clock = RedrawSchedule::Clock;
using std::chrono::milliseconds;

// Draws frames `step` apart from `start` while the schedule asks, at most `limit`; how many.
int framesDrawn(RedrawSchedule& schedule, Clock::time_point& now, milliseconds step,
                int limit = 1000) {
  int frames = 0;
  while (frames < limit && schedule.shouldDraw(now)) {
    schedule.drawn(now);
    ++frames;
    now += step;
  }
  return frames;
}

TEST(RedrawSchedule, TheFirstFrameIsDrawnThenItRests) {
  RedrawSchedule schedule;
  Clock::time_point now{};
  EXPECT_EQ(framesDrawn(schedule, now, milliseconds(16)), 1);
  EXPECT_FALSE(schedule.shouldDraw(now));
  EXPECT_GT(schedule.waitSeconds(now), 0.0);
  EXPECT_LE(schedule.waitSeconds(now), 0.1);  // the watched files are looked at
  EXPECT_TRUE(schedule.restingSince(now).has_value());
}

TEST(RedrawSchedule, AChangeIsDrawnAndSettlesForTheSettleTime) {
  RedrawSchedule schedule;
  Clock::time_point now{};
  framesDrawn(schedule, now, milliseconds(16));
  schedule.changed(now);
  EXPECT_TRUE(schedule.shouldDraw(now));
  EXPECT_EQ(schedule.waitSeconds(now), 0.0);
  // 300 ms of 16 ms frames: 19 frames, then rest.
  EXPECT_EQ(framesDrawn(schedule, now, milliseconds(16)), 19);
  EXPECT_FALSE(schedule.shouldDraw(now));
}

TEST(RedrawSchedule, ASlowMachineStillDrawsTheSettleFrames) {
  RedrawSchedule schedule;
  Clock::time_point now{};
  framesDrawn(schedule, now, milliseconds(16));
  schedule.changed(now);
  // Frames of 500 ms: the settle time is over after the first, the three frames are drawn.
  EXPECT_EQ(framesDrawn(schedule, now, milliseconds(500)), RedrawSchedule::kSettleFrames);
}

TEST(RedrawSchedule, ContinuousModeAlwaysDraws) {
  RedrawSchedule schedule;
  schedule.setContinuous(true);
  Clock::time_point now{};
  EXPECT_EQ(framesDrawn(schedule, now, milliseconds(16), 500), 500);
  EXPECT_EQ(schedule.waitSeconds(now), 0.0);
}

TEST(RedrawSchedule, ARequestedTimeDrawsOneFrameThen) {
  RedrawSchedule schedule;
  Clock::time_point now{};
  framesDrawn(schedule, now, milliseconds(16));
  schedule.requestAt(now + milliseconds(40));
  EXPECT_FALSE(schedule.shouldDraw(now));
  EXPECT_NEAR(schedule.waitSeconds(now), 0.040, 1e-9);  // sleeps until then, not 100 ms
  now += milliseconds(40);
  EXPECT_EQ(framesDrawn(schedule, now, milliseconds(16)), 1);
}

}  // namespace
}  // namespace phong
