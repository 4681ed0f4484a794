#include "util/cpu_usage.hpp"

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace thermosed {

namespace {

std::string firstLine(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  return s;
}

// utime + stime of a /proc/.../stat line, in seconds (fields 14 and 15, after the
// parenthesised name, which may itself hold spaces).
double cpuSecondsOfStat(const std::string& stat) {
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream in(stat.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && in >> field; ++i) {
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

std::string withoutNumberSuffix(std::string name) {
  auto end = name.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  if (end < name.size() && end > 0 && name[end - 1] == '-') name.resize(end - 1);
  return name;
}

}  // namespace

CpuUsage CpuUsage::sample(const std::vector<std::string>& others) {
  namespace fs = std::filesystem;
  CpuUsage u;
  std::error_code ec;
  for (const auto& task : fs::directory_iterator("/proc/self/task", ec)) {
    const std::string name = withoutNumberSuffix(firstLine(task.path() / "comm"));
    u.threads[name] += cpuSecondsOfStat(firstLine(task.path() / "stat"));
    ++u.thread_count;
  }
  if (!others.empty()) {
    for (const auto& proc : fs::directory_iterator("/proc", ec)) {
      const std::string pid = proc.path().filename().string();
      if (pid.empty() || !std::isdigit(static_cast<unsigned char>(pid[0]))) continue;
      const std::string name = firstLine(proc.path() / "comm");
      for (const auto& want : others)
        if (name == want) u.processes[name] += cpuSecondsOfStat(firstLine(proc.path() / "stat"));
    }
  }
  // /proc/stat "cpu user nice system idle iowait irq softirq steal ...", in clock ticks.
  std::istringstream in(firstLine("/proc/stat"));
  std::string cpu;
  unsigned long long v[8] = {};
  in >> cpu;
  for (auto& x : v) in >> x;
  const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  u.machine_idle = static_cast<double>(v[3] + v[4]) / tick;
  u.machine_steal = static_cast<double>(v[7]) / tick;
  u.machine_busy = static_cast<double>(v[0] + v[1] + v[2] + v[5] + v[6]) / tick;
  return u;
}

CpuUsage CpuUsage::since(const CpuUsage& earlier) const {
  CpuUsage d = *this;
  for (auto& [name, s] : d.threads)
    if (auto it = earlier.threads.find(name); it != earlier.threads.end()) s -= it->second;
  for (auto& [name, s] : d.processes)
    if (auto it = earlier.processes.find(name); it != earlier.processes.end()) s -= it->second;
  d.machine_busy -= earlier.machine_busy;
  d.machine_idle -= earlier.machine_idle;
  d.machine_steal -= earlier.machine_steal;
  return d;
}

}  // namespace thermosed
