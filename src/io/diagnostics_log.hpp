#pragma once
// diagnostics.csv: one row per sample, one column per diagnostic name. The file is
// rewritten atomically at every flush, so it is always complete.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace thermosed {

class DiagnosticsLog {
 public:
  explicit DiagnosticsLog(std::filesystem::path path) : path_(std::move(path)) {}
  void add(long step, double time, const std::map<std::string, double>& values);
  void flush() const;
  bool empty() const { return rows_.empty(); }
  long lastStep() const { return rows_.empty() ? -1 : rows_.back().step; }

 private:
  struct Row {
    long step;
    double time;
    std::map<std::string, double> values;
  };
  std::filesystem::path path_;
  std::vector<Row> rows_;
};

}  // namespace thermosed
