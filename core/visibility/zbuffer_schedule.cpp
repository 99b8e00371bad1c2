#include "visibility/zbuffer_schedule.h"

#include <algorithm>

namespace cgw {

ZBufferSchedule::ZBufferSchedule(const ScreenScene& scene, int band_rows, int shares)
    : scene_(scene), shares_(std::max(shares, 1)) {
  const int slots = shares > 1 ? 2 : 1;
  // Two sets of half a chunk each: the bins hold what one set of whole chunks held.
  const std::size_t entries = BandBins::kChunkEntries / static_cast<std::size_t>(slots);
  for (int k = 0; k < slots; ++k)
    slots_.emplace_back(BandBins(scene.height(), band_rows, shares, entries));
  band_chunks_drawn_.assign(static_cast<std::size_t>(slots_[0].bins.bands()), 0);
  plan_next_locked();
}

std::size_t ZBufferSchedule::storage_bytes() const {
  std::size_t bytes = 0;
  for (const Slot& s : slots_) bytes += s.bins.storage_bytes();
  return bytes;
}

// The next chunk goes into the free set of bins once the chunk before it is binned (its end
// is where the next one starts). An empty scene still has one chunk: its bands clear and
// finish the frame.
void ZBufferSchedule::plan_next_locked() {
  if (all_planned_ || !next_known_) return;
  Slot& s = slots_[static_cast<std::size_t>(chunks_planned_) % slots_.size()];
  if (s.phase != Slot::Phase::free) return;
  s.bins.plan(scene_, next_polygon_);
  s.phase = Slot::Phase::filling;
  s.chunk = chunks_planned_++;
  s.shares_taken = s.shares_done = s.bands_done = 0;
  std::fill(s.band_taken.begin(), s.band_taken.end(), 0);
  next_known_ = false;
}

bool ZBufferSchedule::take_locked(ZBufferWork& work, int worker) {
  if (finished_ || error_) {
    work = {};
    return true;
  }
  if (!prepare_taken_) {
    prepare_taken_ = true;
    work = {ZBufferWork::Kind::prepare, 0, 0, false, false};
    return true;
  }
  const int slots = static_cast<int>(slots_.size());
  for (int k = 0; k < slots; ++k) {  // a share to bin first: the next chunk's bands wait for it
    Slot& s = slots_[static_cast<std::size_t>(k)];
    if (s.phase == Slot::Phase::filling && s.shares_taken < s.bins.planned_shares()) {
      work = {ZBufferWork::Kind::fill, k, s.shares_taken++, false, false};
      return true;
    }
  }
  // A band of the older chunk being drawn first, then of the newer one.
  const int older = slots == 1 || slots_[0].chunk <= slots_[1].chunk ? 0 : 1;
  for (int n = 0; n < slots; ++n) {
    const int k = n == 0 ? older : 1 - older;
    Slot& s = slots_[static_cast<std::size_t>(k)];
    if (s.phase != Slot::Phase::drawing || !prepared_) continue;
    const std::size_t bands = s.band_taken.size();
    const auto owner = [&](std::size_t b) {
      return static_cast<int>(b * static_cast<std::size_t>(shares_) / bands);
    };
    for (int pass = 0; pass < 2; ++pass) {  // the worker's own bands, then any
      for (std::size_t b = 0; b < bands; ++b) {
        if (s.band_taken[b] || band_chunks_drawn_[b] != s.chunk) continue;
        if (pass == 0 && owner(b) != worker) continue;
        s.band_taken[b] = 1;
        work = {ZBufferWork::Kind::draw, k, static_cast<int>(b), s.chunk == 0, s.last};
        return true;
      }
    }
  }
  return false;
}

ZBufferWork ZBufferSchedule::take(int worker) {
  std::unique_lock lock(mutex_);
  ZBufferWork work;
  while (!take_locked(work, worker)) {
    ++waiting_;
    ready_.wait(lock);
    --waiting_;
  }
  return work;
}

void ZBufferSchedule::complete(const ZBufferWork& work) {
  const std::lock_guard lock(mutex_);
  Slot& s = slots_[static_cast<std::size_t>(work.slot)];
  if (work.kind == ZBufferWork::Kind::prepare) {
    prepared_ = true;
  } else if (work.kind == ZBufferWork::Kind::fill) {
    if (++s.shares_done == s.bins.planned_shares()) {
      next_polygon_ = s.bins.finish();
      next_known_ = true;
      s.last = next_polygon_ >= scene_.polygons.size();
      all_planned_ = s.last;
      s.phase = s.bins.bands() > 0 ? Slot::Phase::drawing : Slot::Phase::free;
      finished_ = s.last && s.bins.bands() == 0;  // an image without rows
    }
  } else if (work.kind == ZBufferWork::Kind::draw) {
    ++band_chunks_drawn_[static_cast<std::size_t>(work.index)];
    if (++s.bands_done == s.bins.bands()) {
      s.phase = Slot::Phase::free;
      finished_ = s.last;
    }
  }
  plan_next_locked();
  if (waiting_ > 0) ready_.notify_all();
}

void ZBufferSchedule::fail(std::exception_ptr error) {
  const std::lock_guard lock(mutex_);
  if (!error_) error_ = error;
  if (waiting_ > 0) ready_.notify_all();
}

void ZBufferSchedule::rethrow_if_failed() const {
  if (error_) std::rethrow_exception(error_);
}

}  // namespace cgw
