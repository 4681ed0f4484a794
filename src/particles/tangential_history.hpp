#pragma once
// The tangential spring of every ongoing contact, kept between sub-steps and fluid steps
// and keyed by the discs' ids (not their array indices, which the caller may reorder).
// A contact that was not visited during a sweep has ended: endSweep() drops its spring.
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "particles/dem_domain.hpp"

namespace thermosed {
class ByteWriter;
class ByteReader;
}  // namespace thermosed

namespace thermosed::particles {

class TangentialHistory {
 public:
  void beginSweep() { ++sweep_; }
  // The spring of the pair, oriented along the tangent of the normal from the lower id to
  // the higher one (the caller flips its sign for the other orientation). 0 when new.
  double& pairSpring(long lower_id, long higher_id) { return touch(Key{lower_id, higher_id, -1}); }
  double& wallSpring(long id, Wall w) { return touch(Key{id, 0, static_cast<int>(w)}); }
  void endSweep();

  std::size_t size() const { return springs_.size(); }
  // The stored value, or nullptr when the contact has none (read-only, for tests/output).
  const double* findPair(long lower_id, long higher_id) const;
  const double* findWall(long id, Wall w) const;
  // Every spring and the sweep counter (restarts continue the contacts exactly).
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  struct Key {
    long a, b;
    int wall;  // -1 for a pair
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = static_cast<std::uint64_t>(k.a) * 0x9E3779B97F4A7C15ull;
      h ^= static_cast<std::uint64_t>(k.b) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
      h ^= static_cast<std::uint64_t>(k.wall + 1) * 0xC2B2AE3D27D4EB4Full;
      return static_cast<std::size_t>(h);
    }
  };
  struct Entry {
    double spring = 0.0;
    std::uint64_t sweep = 0;
  };
  double& touch(const Key& k);

  std::unordered_map<Key, Entry, KeyHash> springs_;
  std::uint64_t sweep_ = 0;
};

}  // namespace thermosed::particles
