#pragma once
// Wall time spent per named phase of a run ("lattice", "immersed_boundary", "output", ...),
// summed over steps, in order of first appearance. A Scope times one block:
//   { PhaseTimes::Scope s(times, "lattice"); lattice.advance(1); }
// A null PhaseTimes* makes Scope a no-op, so untimed callers pay nothing but a branch.
#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace thermosed {

class PhaseTimes {
 public:
  struct Entry {
    std::string name;
    double seconds = 0.0;
    long calls = 0;
  };

  void add(std::string_view name, double seconds) {
    for (Entry& e : entries_)
      if (e.name == name) {
        e.seconds += seconds;
        ++e.calls;
        return;
      }
    entries_.push_back({std::string(name), seconds, 1});
  }
  const std::vector<Entry>& entries() const { return entries_; }
  double total() const {
    double t = 0.0;
    for (const Entry& e : entries_) t += e.seconds;
    return t;
  }
  double seconds(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return e.seconds;
    return 0.0;
  }
  void clear() { entries_.clear(); }

  class Scope {
   public:
    Scope(PhaseTimes* times, std::string_view name) : times_(times), name_(name) {
      if (times_) start_ = std::chrono::steady_clock::now();
    }
    ~Scope() {
      if (times_) times_->add(name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseTimes* times_;
    std::string_view name_;  // the caller keeps the text alive (a literal or a module's name)
    std::chrono::steady_clock::time_point start_;
  };

 private:
  std::vector<Entry> entries_;
};

}  // namespace thermosed
