#pragma once
#include "bench/bench_command.hpp"

namespace thermosed {

// MLUPS of the fused kernels (flow; flow + temperature with Boussinesq coupling) in
// float and double, on one and on all threads, each as a fraction of the DRAM
// bandwidth roofline measured in the same run.
int benchLbm(const BenchOptions& options);

}  // namespace thermosed
