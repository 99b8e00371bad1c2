// The order of the z-buffer's work on several threads: chunk after chunk of the scene is binned
// (zbuffer_bins.h) into one of two sets of bins (one, on one thread), share by share, while the
// previous chunk's bands are drawn from the other set. Threads take items as they come free: a
// share to bin, or a band to draw once its chunk is binned and the same band of the chunk before is
// drawn (so a band sees its polygons in id order). The first item prepares the frame: the buffers'
// allocation and clearing (0.2 ms at 1024x768) overlap the first chunk's binning, and bands
// wait for it. No barrier: a thread that is slow to start, or loses
// its core, holds up only the item it holds, and one thread alone finishes the frame.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <utility>
#include <vector>

#include "visibility/zbuffer_bins.h"

namespace cgw {

struct ZBufferWork {
  enum class Kind { prepare, fill, draw, done };  // prepare: allocate and clear the frame
  Kind kind = Kind::done;
  int slot = 0;              // which bins
  int index = 0;             // the share to bin, or the band to draw
  bool first_chunk = false;  // a band of the first chunk: it clears the band's buffers first
  bool last_chunk = false;   // ... of the last: it finishes the band's pixels after
};

class ZBufferSchedule {
 public:
  // `shares` per chunk; with more than one, two sets of bins of half a chunk each (one thread
  // has no use for a chunk binned ahead: on one thread, doubling the footprint of the bins cost
  // about 20 %).
  ZBufferSchedule(const ScreenScene& scene, int band_rows, int shares);
  // The next item for worker `worker` (0 .. shares - 1), waiting while every remaining one
  // depends on work in progress; `done` when the frame is drawn or an item failed. A worker
  // takes the bands of its own share of the image first (band b belongs to worker
  // b * shares / bands), so that from chunk to chunk a band's rows stay in the cache of the core
  // that drew them; it takes another's when it has none ready.
  ZBufferWork take(int worker);
  void complete(const ZBufferWork& work);
  void fail(std::exception_ptr error);
  void rethrow_if_failed() const;
  BandBins& bins(int slot) { return slots_[static_cast<std::size_t>(slot)].bins; }
  std::size_t storage_bytes() const;

 private:
  struct Slot {
    explicit Slot(BandBins b)
        : bins(std::move(b)), band_taken(static_cast<std::size_t>(bins.bands()), 0) {}
    BandBins bins;
    enum class Phase { free, filling, drawing } phase = Phase::free;
    int chunk = -1;
    bool last = false;
    int shares_taken = 0, shares_done = 0, bands_done = 0;
    std::vector<char> band_taken;
  };
  bool take_locked(ZBufferWork& work, int worker);
  void plan_next_locked();

  const ScreenScene& scene_;
  std::mutex mutex_;
  std::condition_variable ready_;
  int waiting_ = 0;
  int shares_ = 1;
  std::vector<Slot> slots_;
  std::vector<int> band_chunks_drawn_;  // per band, how many chunks have drawn it
  std::size_t next_polygon_ = 0;        // where the next chunk starts, once known
  bool next_known_ = true;              // false while the chunk before it is being binned
  bool all_planned_ = false;            // the last chunk is planned
  int chunks_planned_ = 0;
  bool finished_ = false;
  bool prepare_taken_ = false, prepared_ = false;
  std::exception_ptr error_;
};

}  // namespace cgw
