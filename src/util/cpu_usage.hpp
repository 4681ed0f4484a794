#pragma once
// Where a machine's CPU time went over an interval: this process's threads summed by name,
// other processes by name (an X server), and the whole machine from /proc/stat (with the
// time a hypervisor stole). bench gui uses it to show what the window costs the simulation.
// Linux only (reads /proc); elsewhere every figure is zero.
#include <map>
#include <string>
#include <vector>

namespace thermosed {

struct CpuUsage {
  // CPU seconds since an arbitrary start, per thread name with any "-N" suffix dropped
  // (Mesa names its rasterizer threads llvmpipe-0, llvmpipe-1, ...).
  std::map<std::string, double> threads;
  std::map<std::string, double> processes;  // other processes, by the names asked for
  double machine_busy = 0, machine_idle = 0, machine_steal = 0;  // seconds summed over every core
  int thread_count = 0;

  // Now, for this process and the processes named in `others`.
  static CpuUsage sample(const std::vector<std::string>& others = {});
  // The CPU time used between `earlier` and this sample.
  CpuUsage since(const CpuUsage& earlier) const;
};

}  // namespace thermosed
