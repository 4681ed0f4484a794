#include "sim/snapshot_buffer.hpp"

#include <stdexcept>

namespace thermosed {

SnapshotBuffer::SnapshotBuffer(Mode mode, std::size_t capacity) : mode_(mode), capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("SnapshotBuffer capacity must be at least 1");
}

bool SnapshotBuffer::publish(std::shared_ptr<const Snapshot> snapshot, bool* was_replaced) {
  if (was_replaced) *was_replaced = false;
  std::shared_ptr<const Snapshot> replaced;  // released outside the lock: freeing a big snapshot takes time
  {
    std::unique_lock lock(mutex_);
    if (closed_) return false;
    if (mode_ == Mode::EveryFrame) {
      if (pending_.size() >= capacity_) {
        const auto start = std::chrono::steady_clock::now();
        not_full_.wait(lock, [&] { return closed_ || pending_.size() < capacity_; });
        stats_.producer_wait_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (closed_) return false;
      }
    } else if (!pending_.empty()) {
      replaced = std::move(pending_.front());
      pending_.clear();
      ++stats_.dropped;
      if (was_replaced) *was_replaced = true;
    }
    pending_.push_back(std::move(snapshot));
    ++stats_.published;
  }
  not_empty_.notify_one();
  return true;
}

std::shared_ptr<const Snapshot> SnapshotBuffer::popLocked() {
  auto s = std::move(pending_.front());
  pending_.pop_front();
  ++stats_.taken;
  return s;
}

std::shared_ptr<const Snapshot> SnapshotBuffer::take() {
  std::shared_ptr<const Snapshot> s;
  {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [&] { return closed_ || !pending_.empty(); });
    if (pending_.empty()) return nullptr;
    s = popLocked();
  }
  not_full_.notify_one();
  return s;
}

std::shared_ptr<const Snapshot> SnapshotBuffer::takeFor(std::chrono::milliseconds timeout) {
  std::shared_ptr<const Snapshot> s;
  {
    std::unique_lock lock(mutex_);
    if (!not_empty_.wait_for(lock, timeout, [&] { return closed_ || !pending_.empty(); })) return nullptr;
    if (pending_.empty()) return nullptr;
    s = popLocked();
  }
  not_full_.notify_one();
  return s;
}

std::shared_ptr<const Snapshot> SnapshotBuffer::tryTake() {
  std::shared_ptr<const Snapshot> s;
  {
    std::lock_guard lock(mutex_);
    if (pending_.empty()) return nullptr;
    s = popLocked();
  }
  not_full_.notify_one();
  return s;
}

void SnapshotBuffer::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  not_empty_.notify_all();
  not_full_.notify_all();
}

bool SnapshotBuffer::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

SnapshotBuffer::Stats SnapshotBuffer::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace thermosed
