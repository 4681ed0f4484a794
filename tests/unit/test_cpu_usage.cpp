// CpuUsage (bench gui's breakdown of where the cores went) reads /proc. Reference: a thread
// that spins for a known wall time uses that much CPU time (Linux accounts utime + stime in
// clock ticks, 1/100 s here, so the tolerance is a few ticks plus the scheduler's share).
#include <gtest/gtest.h>
#include <pthread.h>

#include <chrono>
#include <thread>

#include "util/cpu_usage.hpp"

namespace thermosed {
namespace {

void spinFor(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  volatile double x = 0;
  while (std::chrono::steady_clock::now() < end) x = x + 1.0;
}

TEST(CpuUsage, ASpinningNamedThreadIsChargedItsWallTime) {
  const CpuUsage before = CpuUsage::sample();
  std::thread spinner([] {
    pthread_setname_np(pthread_self(), "spinner-3");  // the "-3" is dropped: one name for a pool
    spinFor(0.4);
  });
  // Sampled while the thread is alive: a finished thread leaves /proc/self/task.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const CpuUsage during = CpuUsage::sample().since(before);
  spinner.join();
  ASSERT_TRUE(during.threads.count("spinner")) << "thread names seen: " << during.thread_count;
  // 0.3 s of wall time spent spinning. CI runs two tests at a time on two cores, so the
  // spinner may get well under its core: at least a tenth of it, never more than the wall
  // time plus two ticks.
  EXPECT_GT(during.threads.at("spinner"), 0.03);
  EXPECT_LT(during.threads.at("spinner"), 0.32);
  // The whole machine was busy for at least as long as the spinner.
  EXPECT_GE(during.machine_busy + 0.02, during.threads.at("spinner"));
  EXPECT_GT(during.machine_busy + during.machine_idle + during.machine_steal, 0.25);
}

}  // namespace
}  // namespace thermosed
