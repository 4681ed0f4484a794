#pragma once
// A run: a Simulation advanced step by step, followed by a list of named steps that
// observe it (health checks, diagnostics, snapshots, file output, the renderer's handoff).
// Modelled on waLBerla's time loop and Palabos's named data processors: every step has a
// name and a period, is timed under its name, and may stop the run with a status. `run`,
// `bench`, `validate`, the window and restarts all drive the same object.
//
//   Run run(sim);
//   run.addStep("health", 100, [&](Run& r) { return healthy ? StepOutcome{} : StepOutcome::stop(...); });
//   RunResult result = run.advanceTo(10000);
//
// Parameter changes from another thread (the window) are posted with post() and applied
// between two steps, in the order posted, on the thread that advances the run.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "util/phase_times.hpp"

namespace thermosed {

struct StepOutcome {
  bool stop = false;
  std::string status;   // "diverged", "steady", "interrupted", ... when stop
  std::string message;  // where and why
  static StepOutcome stopWith(std::string status, std::string message = {}) {
    return {true, std::move(status), std::move(message)};
  }
};

struct RunResult {
  std::string status = "completed";  // or the status of the step that stopped the run
  std::string message;
  long steps = 0;        // steps done when the run returned
  double wall_s = 0.0;   // wall time spent in advanceTo
};

class Run {
 public:
  using Action = std::function<StepOutcome(Run&)>;
  using Change = std::function<void(Simulation&)>;

  explicit Run(Simulation& simulation) : sim_(simulation) {}

  // Appends a step that runs after every `every`-th simulation step (every <= 0: only when
  // called through runStepNow). Steps run in the order they were added. A step that is
  // not `timed` times its own parts through times() (e.g. "snapshot" and "output" inside
  // one output step), so that no second counts twice.
  void addStep(std::string name, long every, Action action, bool timed = true);
  // A disabled step is skipped (bench slowdown switches the renderer's off and on).
  void setEnabled(const std::string& name, bool enabled);
  bool hasStep(const std::string& name) const;
  // Runs one named step at once (e.g. the final output), timed like the others.
  StepOutcome runStepNow(const std::string& name);

  // Advances until `total_steps` simulation steps are done or a step stops the run.
  RunResult advanceTo(long total_steps);
  // A stop request from another thread (or a signal handler's flag polled by a step).
  void requestStop(std::string status) {
    std::lock_guard lock(mutex_);
    stop_status_ = std::move(status);
    stop_requested_ = true;
  }

  // Thread-safe: `change` is applied between two steps, before the next one starts.
  void post(Change change);
  // Applies the posted changes now (advanceTo does this before every step).
  void applyPostedChanges();

  Simulation& simulation() { return sim_; }
  const Simulation& simulation() const { return sim_; }
  // Seconds spent per phase: the simulation's parts ("lattice", module names) and every
  // named step, summed since the start or the last resetTimes().
  const PhaseTimes& times() const { return times_; }
  PhaseTimes& times() { return times_; }
  void resetTimes() { times_.clear(); }

 private:
  struct Step {
    std::string name;
    long every = 1;
    Action action;
    bool timed = true;
    bool enabled = true;
  };
  StepOutcome runStep(Step& step);

  Simulation& sim_;
  std::vector<Step> steps_;
  PhaseTimes times_;
  std::mutex mutex_;  // guards posted_, stop_*
  std::vector<Change> posted_;
  std::atomic<bool> has_posted_{false};
  bool stop_requested_ = false;
  std::string stop_status_;
};

}  // namespace thermosed
