// The simulation-to-renderer handoff under a fast producer and a slow consumer. No VTK:
// this also builds with -DTHERMOSED_TSAN=ON -DTHERMOSED_WITH_RENDER=OFF, where
// ThreadSanitizer checks that no snapshot is written while it is being read.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "sim/snapshot_buffer.hpp"

using namespace thermosed;
using namespace std::chrono_literals;

namespace {

constexpr int kNodes = 4096;

// Every value of a snapshot encodes its step; a snapshot mixing two steps is torn.
std::shared_ptr<const Snapshot> stamped(long step) {
  auto s = std::make_shared<Snapshot>();
  s->step = step;
  s->nx = 64;
  s->ny = 64;
  s->temperature.assign(kNodes, static_cast<double>(step));
  s->ux.assign(kNodes, static_cast<double>(step) * 2);
  s->particles.resize(3);
  for (auto& p : s->particles) p.id = static_cast<int>(step);
  s->diagnostics["step"] = static_cast<double>(step);
  return s;
}

bool whole(const Snapshot& s) {
  for (int i = 0; i < kNodes; ++i)
    if (s.temperature[i] != s.step || s.ux[i] != 2.0 * s.step) return false;
  for (const auto& p : s.particles)
    if (p.id != s.step) return false;
  return s.diagnostics.at("step") == s.step;
}

}  // namespace

TEST(SnapshotBuffer, FastProducerSlowConsumerSeesOnlyWholeNewerSnapshots) {
  SnapshotBuffer buffer(SnapshotBuffer::Mode::LatestOnly);
  constexpr long kSteps = 3000;
  std::atomic<long> torn{0}, backwards{0}, seen{0};
  std::thread consumer([&] {
    long last = -1;
    while (auto s = buffer.take()) {
      if (!whole(*s)) ++torn;
      if (s->step <= last) ++backwards;
      last = s->step;
      ++seen;
      std::this_thread::sleep_for(200us);  // a renderer far slower than the simulation
    }
  });
  for (long step = 0; step < kSteps; ++step) ASSERT_TRUE(buffer.publish(stamped(step)));
  buffer.close();
  consumer.join();
  const auto st = buffer.stats();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_EQ(st.published, kSteps);
  EXPECT_EQ(st.taken, seen.load());
  EXPECT_EQ(st.taken + st.dropped, kSteps);  // every snapshot is either drawn or counted
  EXPECT_GT(st.dropped, 0);
}

TEST(SnapshotBuffer, EveryFrameModeLosesNothingAndKeepsOrder) {
  SnapshotBuffer buffer(SnapshotBuffer::Mode::EveryFrame, 2);
  constexpr long kSteps = 300;
  std::vector<long> steps;
  std::atomic<long> torn{0};
  std::thread consumer([&] {
    while (auto s = buffer.take()) {
      if (!whole(*s)) ++torn;
      steps.push_back(s->step);
      std::this_thread::sleep_for(100us);
    }
  });
  for (long step = 0; step < kSteps; ++step) ASSERT_TRUE(buffer.publish(stamped(step)));
  buffer.close();
  consumer.join();
  ASSERT_EQ(steps.size(), static_cast<size_t>(kSteps));
  for (long k = 0; k < kSteps; ++k) EXPECT_EQ(steps[k], k);
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(buffer.stats().dropped, 0);
  EXPECT_GT(buffer.stats().producer_wait_s, 0.0);  // the simulation was held back
}

TEST(SnapshotBuffer, CloseDrainsPendingThenEnds) {
  SnapshotBuffer buffer(SnapshotBuffer::Mode::EveryFrame, 3);
  buffer.publish(stamped(1));
  buffer.publish(stamped(2));
  buffer.close();
  EXPECT_FALSE(buffer.publish(stamped(3)));
  ASSERT_NE(buffer.take(), nullptr);
  ASSERT_NE(buffer.take(), nullptr);
  EXPECT_EQ(buffer.take(), nullptr);
  EXPECT_EQ(buffer.stats().published, 2);
}

TEST(SnapshotBuffer, CloseReleasesABlockedPublisher) {
  SnapshotBuffer buffer(SnapshotBuffer::Mode::EveryFrame, 1);
  ASSERT_TRUE(buffer.publish(stamped(0)));
  std::atomic<int> result{-1};
  std::thread producer([&] { result = buffer.publish(stamped(1)) ? 1 : 0; });  // waits: buffer full
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(result, -1);
  buffer.close();  // e.g. the renderer died: the simulation must not hang
  producer.join();
  EXPECT_EQ(result, 0);
}

TEST(SnapshotBuffer, LatestOnlyKeepsTheNewest) {
  SnapshotBuffer buffer;
  EXPECT_EQ(buffer.tryTake(), nullptr);
  EXPECT_EQ(buffer.takeFor(1ms), nullptr);
  for (long k = 0; k < 5; ++k) buffer.publish(stamped(k));
  auto s = buffer.tryTake();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->step, 4);
  EXPECT_EQ(buffer.stats().dropped, 4);
  EXPECT_EQ(buffer.tryTake(), nullptr);
}
