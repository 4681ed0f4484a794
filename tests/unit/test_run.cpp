// The Run: named steps at their periods, stops, the time split, and parameter changes
// posted from another thread and applied between two steps.
// (Run is spelled thermosed::Run here: inside a TEST body, plain Run names testing::Test::Run.)
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "sim/run.hpp"

using namespace thermosed;

namespace {

// A small periodic shear wave (lattice units): cheap, and it changes every step.
SimulationSetup shearWave(double tau_f = 0.8) {
  SimulationSetup s;
  s.name = "shear-wave";
  s.lattice.nx = 32;
  s.lattice.ny = 16;
  s.lattice.tau_f = tau_f;
  s.lattice.boundaries.setPeriodicAll();
  s.initial = [](int, int y) {
    NodeMoments m;
    m.ux = 0.02 * std::sin(2.0 * M_PI * (y + 0.5) / 16.0);
    return m;
  };
  return s;
}

MacroFields moments(const Simulation& sim) {
  MacroFields m;
  sim.lattice().computeMoments(m);
  return m;
}

}  // namespace

TEST(RunLoop, StepsRunAtTheirPeriodsInOrder) {
  Simulation sim(shearWave());
  thermosed::Run run(sim);
  std::vector<std::string> calls;
  run.addStep("every3", 3, [&](thermosed::Run& r) {
    calls.push_back("every3@" + std::to_string(r.simulation().stepsDone()));
    return StepOutcome{};
  });
  run.addStep("every2", 2, [&](thermosed::Run& r) {
    calls.push_back("every2@" + std::to_string(r.simulation().stepsDone()));
    return StepOutcome{};
  });
  run.addStep("never", 0, [&](thermosed::Run&) {
    calls.push_back("never");
    return StepOutcome{};
  });
  const RunResult r = run.advanceTo(6);
  EXPECT_EQ(r.status, "completed");
  EXPECT_EQ(r.steps, 6);
  const std::vector<std::string> expected{"every2@2", "every3@3", "every2@4", "every3@6", "every2@6"};
  EXPECT_EQ(calls, expected);
  EXPECT_THROW(run.addStep("every2", 1, [](thermosed::Run&) { return StepOutcome{}; }), std::logic_error);
  // A step with period 0 runs only when asked.
  run.runStepNow("never");
  EXPECT_EQ(calls.back(), "never");
}

TEST(RunLoop, AStepStopsTheRunWithItsStatus) {
  Simulation sim(shearWave());
  thermosed::Run run(sim);
  bool later_step_ran_at_7 = false;
  run.addStep("stop-at-7", 1, [](thermosed::Run& r) {
    return r.simulation().stepsDone() == 7 ? StepOutcome::stopWith("steady", "converged") : StepOutcome{};
  });
  run.addStep("after", 1, [&](thermosed::Run& r) {
    if (r.simulation().stepsDone() == 7) later_step_ran_at_7 = true;
    return StepOutcome{};
  });
  const RunResult r = run.advanceTo(100);
  EXPECT_EQ(r.status, "steady");
  EXPECT_EQ(r.message, "converged");
  EXPECT_EQ(r.steps, 7);
  EXPECT_FALSE(later_step_ran_at_7);  // the steps after a stopping one do not run
}

TEST(RunLoop, DisabledStepIsSkipped) {
  Simulation sim(shearWave());
  thermosed::Run run(sim);
  int calls = 0;
  run.addStep("count", 1, [&](thermosed::Run&) {
    ++calls;
    return StepOutcome{};
  });
  run.advanceTo(5);
  run.setEnabled("count", false);
  run.advanceTo(10);
  run.setEnabled("count", true);
  run.advanceTo(12);
  EXPECT_EQ(calls, 7);
  EXPECT_THROW(run.setEnabled("missing", false), std::logic_error);
}

TEST(RunLoop, TimeSplitNamesTheLatticeAndEveryTimedStep) {
  Simulation sim(shearWave());
  thermosed::Run run(sim);
  run.addStep("diagnostics", 10, [](thermosed::Run& r) {
    (void)r.simulation().diagnostics();
    return StepOutcome{};
  });
  run.addStep("untimed", 1, [](thermosed::Run&) { return StepOutcome{}; }, /*timed=*/false);
  const RunResult r = run.advanceTo(200);
  const PhaseTimes& t = run.times();
  ASSERT_EQ(t.entries().size(), 2u);  // "lattice" and "diagnostics"; the untimed step is not listed
  EXPECT_EQ(t.entries()[0].name, "lattice");
  EXPECT_EQ(t.entries()[0].calls, 200);
  EXPECT_EQ(t.entries()[1].name, "diagnostics");
  EXPECT_EQ(t.entries()[1].calls, 20);
  // Parts are timed once each: their sum cannot exceed the wall time of the loop.
  EXPECT_GT(t.seconds("lattice"), 0.0);
  EXPECT_LE(t.total(), r.wall_s);
}

TEST(RunLoop, ChangePostedFromAnotherThreadAppliesBetweenStepsExactly) {
  // A relaxation-time change posted while the run goes on takes effect at a step
  // boundary: the result equals, bit for bit, a run that changed tau by hand at the step
  // where the change was applied.
  constexpr long kSteps = 400;
  Simulation sim(shearWave(0.8));
  thermosed::Run run(sim);
  std::atomic<long> applied_at{-1};
  std::atomic<bool> started{false}, posted{false};
  // At step 50 the run waits until the other thread has posted, so that the change
  // certainly arrives while the run is still going (the whole run takes ~20 ms).
  run.addStep("signal", 1, [&](thermosed::Run& r) {
    if (r.simulation().stepsDone() == 50) {
      started = true;
      while (!posted) std::this_thread::yield();
    }
    return StepOutcome{};
  });
  std::thread gui([&] {
    while (!started) std::this_thread::yield();
    run.post([&](Simulation& s) {
      applied_at = s.stepsDone();
      s.lattice().setFlowRelaxation(0.6);
    });
    posted = true;
  });
  run.advanceTo(kSteps);
  gui.join();
  const long k = applied_at.load();
  ASSERT_EQ(k, 50);  // posted during step 50's steps: applied before step 51
  EXPECT_DOUBLE_EQ(sim.lattice().config().tau_f, 0.6);

  Simulation reference(shearWave(0.8));
  for (long n = 0; n < k; ++n) reference.step();
  reference.lattice().setFlowRelaxation(0.6);
  while (reference.stepsDone() < kSteps) reference.step();
  const MacroFields a = moments(sim), b = moments(reference);
  ASSERT_EQ(a.ux.size(), b.ux.size());
  for (std::size_t i = 0; i < a.ux.size(); ++i) {
    ASSERT_EQ(a.ux[i], b.ux[i]) << "node " << i;
    ASSERT_EQ(a.density[i], b.density[i]) << "node " << i;
  }
}

TEST(RunLoop, ManyPostedChangesAllApplyOnceInOrder) {
  Simulation sim(shearWave());
  thermosed::Run run(sim);
  std::vector<int> seen;  // touched only by the run's thread, inside changes
  std::atomic<int> posted{0};
  std::thread poster([&] {
    for (int i = 0; i < 1000; ++i) {
      run.post([&seen, i](Simulation&) { seen.push_back(i); });
      ++posted;
    }
  });
  while (posted < 1000) run.advanceTo(run.simulation().stepsDone() + 1);
  poster.join();
  run.applyPostedChanges();
  ASSERT_EQ(seen.size(), 1000u);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(seen[i], i);
}

TEST(RunLoop, StopRequestedFromAnotherThread) {
  Simulation sim(shearWave());
  thermosed::Run run(sim);
  std::atomic<bool> started{false};
  run.addStep("signal", 1, [&](thermosed::Run&) {
    started = true;
    return StepOutcome{};
  });
  std::thread window([&] {
    while (!started) std::this_thread::yield();
    run.requestStop("interrupted");
  });
  const RunResult r = run.advanceTo(10'000'000);
  window.join();
  EXPECT_EQ(r.status, "interrupted");
  EXPECT_LT(r.steps, 10'000'000);
}
