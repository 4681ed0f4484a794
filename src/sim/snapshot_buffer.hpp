#pragma once
// The handoff between the simulation thread (one producer) and a consumer thread
// that renders or writes files at its own pace. Snapshots are immutable and shared,
// so the consumer never sees one half-written: the producer builds a new one each
// time and publishes the pointer.
//
// LatestOnly (live frames): publish() never waits; if the consumer has not taken the
// previous snapshot yet it is replaced and counted as dropped, so the picture stays
// current while the simulation runs at full speed.
// EveryFrame (movies): publish() waits while `capacity` snapshots are pending, so no
// frame is lost; the simulation slows down to the consumer's pace instead.
//
// No VTK or OpenGL here on purpose: this builds under ThreadSanitizer with the render
// side switched off.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>

#include "sim/snapshot.hpp"

namespace thermosed {

class SnapshotBuffer {
 public:
  enum class Mode { LatestOnly, EveryFrame };

  struct Stats {
    std::int64_t published = 0;  // publish() calls accepted
    std::int64_t taken = 0;      // snapshots handed to the consumer
    std::int64_t dropped = 0;    // replaced before the consumer took them (LatestOnly)
    double producer_wait_s = 0;  // time publish() spent waiting (EveryFrame)
  };

  explicit SnapshotBuffer(Mode mode = Mode::LatestOnly, std::size_t capacity = 2);

  // Producer side. Returns false (and drops nothing) once close() was called.
  // `replaced` (optional) says whether a pending snapshot was dropped for this one.
  bool publish(std::shared_ptr<const Snapshot> snapshot, bool* replaced = nullptr);

  // Consumer side: the oldest pending snapshot (in LatestOnly there is at most one,
  // the newest published). Blocks until one is there; returns nullptr once the buffer
  // is closed and everything published before close() has been taken.
  std::shared_ptr<const Snapshot> take();
  // As take(), but gives up after `timeout` and returns nullptr.
  std::shared_ptr<const Snapshot> takeFor(std::chrono::milliseconds timeout);
  // Never blocks: nullptr when nothing is pending.
  std::shared_ptr<const Snapshot> tryTake();

  // No more publishes; a waiting publish() returns false, take() drains and then ends.
  void close();
  bool closed() const;

  Mode mode() const { return mode_; }
  Stats stats() const;

 private:
  std::shared_ptr<const Snapshot> popLocked();

  const Mode mode_;
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<std::shared_ptr<const Snapshot>> pending_;
  bool closed_ = false;
  Stats stats_;
};

}  // namespace thermosed
