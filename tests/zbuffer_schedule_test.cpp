// The z-buffer's schedule (visibility/zbuffer_schedule.h), driven by hand from one thread as
// two workers would take its items: the frame is prepared first, the shares are binned, then
// each worker draws the bands of its own half of the image before it takes the other's.
#include "visibility/zbuffer_schedule.h"

#include <gtest/gtest.h>

#include <vector>

#include "measure/triangle_soup.h"

namespace cgw {
namespace {

TEST(ZBufferSchedule, EachWorkerDrawsItsOwnBandsFirstThenTakesTheOthers) {
  // 80 rows in bands of 10: worker 0 owns bands 0-3, worker 1 bands 4-7. Few polygons: one chunk.
  const ScreenScene scene = build_screen_scene(make_triangle_soup(
      {.triangles = 200, .width = 64, .height = 80, .depth_complexity = 4, .seed = 5}));
  ZBufferSchedule schedule(scene, 10, 2);
  const ZBufferWork prepare = schedule.take(1);
  ASSERT_EQ(prepare.kind, ZBufferWork::Kind::prepare);
  const ZBufferWork fill0 = schedule.take(0), fill1 = schedule.take(1);
  ASSERT_EQ(fill0.kind, ZBufferWork::Kind::fill);
  ASSERT_EQ(fill1.kind, ZBufferWork::Kind::fill);
  for (const ZBufferWork& w : {prepare, fill0, fill1}) {
    if (w.kind == ZBufferWork::Kind::fill) schedule.bins(w.slot).fill_share(w.index);
    schedule.complete(w);
  }
  const auto draw = [&](int worker) {
    const ZBufferWork w = schedule.take(worker);
    EXPECT_EQ(w.kind, ZBufferWork::Kind::draw);
    EXPECT_TRUE(w.first_chunk);
    EXPECT_TRUE(w.last_chunk);
    schedule.complete(w);
    return w.index;
  };
  // Worker 1 alone first: its own four bands in order, then worker 0's, which has none left.
  std::vector<int> by_one, by_zero;
  for (int k = 0; k < 6; ++k) by_one.push_back(draw(1));
  for (int k = 0; k < 2; ++k) by_zero.push_back(draw(0));
  EXPECT_EQ(by_one, (std::vector<int>{4, 5, 6, 7, 0, 1}));
  EXPECT_EQ(by_zero, (std::vector<int>{2, 3}));
  EXPECT_EQ(schedule.take(0).kind, ZBufferWork::Kind::done);
}

}  // namespace
}  // namespace cgw
