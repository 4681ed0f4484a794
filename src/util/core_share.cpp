#include "util/core_share.hpp"

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace thermosed {

CoreShare::CoreShare(int threads) : total_(threads) {
#ifdef _OPENMP
  if (total_ <= 0) total_ = omp_get_max_threads();
#endif
  total_ = std::max(1, total_);
  applied_ = total_;
}

int CoreShare::simulationThreads() const {
  return std::max(1, total_ - leases_.load(std::memory_order_relaxed));
}

void CoreShare::applyToSimulationThread() {
  const int want = simulationThreads();
  if (want == applied_) return;
#ifdef _OPENMP
  omp_set_num_threads(want);
#endif
  applied_ = want;
}

}  // namespace thermosed
