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
// A lease taken by the picture thread itself comes too late: the thread wakes up while
// both cores run the simulation's next step, and that step then shares two cores among
// three threads. A QueueLease is taken by whoever hands the work over, before the
// handoff, and given back by the worker when its queue is empty (measured on a 1024^2
// cavity with a frame every 50 steps: full-team steps in frame blocks ran 7.8% slower
// than in plain blocks with the worker's own lease).
//
// No OpenMP, VTK or threads of its own: counters and a number.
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

  // One more (acquire) or one fewer (release) picture thread at work. Lease and
  // QueueLease call these; they pair up.
  void acquire() { leases_.fetch_add(1, std::memory_order_relaxed); }
  void release() { leases_.fetch_sub(1, std::memory_order_relaxed); }

  class Lease {
   public:
    explicit Lease(CoreShare* share) : share_(share) {
      if (share_) share_->acquire();
    }
    ~Lease() { release(); }
    // Gives the core back before the end of the scope (e.g. before blocking).
    void release() {
      if (share_) share_->release();
      share_ = nullptr;
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;

   private:
    CoreShare* share_;
  };

  // One lease for a worker thread while anything is queued for it or in its hands:
  //   producer: lease.queued(); hand over;   (cancelled() if the item is refused or replaced)
  //   worker:   take; work; lease.finished();
  // The first outstanding item takes the lease, the last one done gives it back.
  class QueueLease {
   public:
    explicit QueueLease(CoreShare* share) : share_(share) {}
    ~QueueLease() { reset(); }
    void queued() {
      if (outstanding_.fetch_add(1, std::memory_order_acq_rel) == 0 && share_) share_->acquire();
    }
    void finished() {
      if (outstanding_.fetch_sub(1, std::memory_order_acq_rel) == 1 && share_) share_->release();
    }
    void cancelled() { finished(); }
    // The worker is gone: whatever is still counted will never be finished.
    void reset() {
      if (outstanding_.exchange(0, std::memory_order_acq_rel) > 0 && share_) share_->release();
    }
    int outstanding() const { return outstanding_.load(std::memory_order_acquire); }
    QueueLease(const QueueLease&) = delete;
    QueueLease& operator=(const QueueLease&) = delete;

   private:
    CoreShare* share_;
    std::atomic<int> outstanding_{0};
  };

 private:
  int total_;
  int applied_ = 0;
  std::atomic<int> leases_{0};
};

}  // namespace thermosed
