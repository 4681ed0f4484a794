#include "io/diagnostics_log.hpp"

#include <cstdio>
#include <set>

#include "io/atomic_file.hpp"

namespace thermosed {

void DiagnosticsLog::add(long step, double time, const std::map<std::string, double>& values) {
  rows_.push_back({step, time, values});
}

void DiagnosticsLog::flush() const {
  // Columns: the union of every row's names (modules may add some later in a run).
  std::set<std::string> names;
  for (const Row& r : rows_)
    for (const auto& [k, v] : r.values) names.insert(k);
  std::string out = "step,time";
  for (const auto& n : names) out += "," + n;
  out += "\n";
  char buf[64];
  for (const Row& r : rows_) {
    std::snprintf(buf, sizeof buf, "%ld,%.10g", r.step, r.time);
    out += buf;
    for (const auto& n : names) {
      auto it = r.values.find(n);
      if (it == r.values.end()) {
        out += ",";
      } else {
        std::snprintf(buf, sizeof buf, ",%.10g", it->second);
        out += buf;
      }
    }
    out += "\n";
  }
  writeFileAtomically(path_, out);
}

}  // namespace thermosed
