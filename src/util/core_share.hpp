#pragma once
// Shares the machine's cores between the simulation and the threads that turn its
// snapshots into pictures (render, PNG encoding). While a picture thread works it holds
// a Lease, and the simulation runs its next steps on one OpenMP thread fewer. Without
// this the OS time-slices three busy threads over two cores: an OpenMP thread that is
// preempted mid-step leaves its partner spinning at the step's barrier, so every frame
// cost the simulation about twice its own CPU time (measured: a frame every 50 steps of
// a 512^2 cavity slowed the run by 1.9x).
//
//   CoreShare share;                          // all of OpenMP's threads
//   { CoreShare::Lease busy(&share); draw(); } // on a picture thread
//   share.applyToSimulationThread();          // on the simulation thread, before a step
//
// No OpenMP, VTK or threads of its own: a counter and a number.
#include <atomic>

namespace thermosed {

class CoreShare {
 public:
  // `threads` <= 0: omp_get_max_threads() of the constructing thread.
  explicit CoreShare(int threads = 0);

  // Threads the simulation should use now: all, less one per lease, at least one.
  int simulationThreads() const;
  int totalThreads() const { return total_; }

  // Sets the calling thread's OpenMP team size to simulationThreads() when it changed
  // since the last call. Cheap; call it before every step.
  void applyToSimulationThread();


  class Lease {
   public:
    explicit Lease(CoreShare* share) : share_(share) {
      if (share_) share_->leases_.fetch_add(1, std::memory_order_relaxed);
    }
    ~Lease() { release(); }
    // Gives the core back before the end of the scope (e.g. before blocking).
    void release() {
      if (share_) share_->leases_.fetch_sub(1, std::memory_order_relaxed);
      share_ = nullptr;
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;

   private:
    CoreShare* share_;
  };

 private:
  int total_;
  int applied_ = 0;
  std::atomic<int> leases_{0};
};

}  // namespace thermosed
