#include "particles/tangential_history.hpp"

#include <algorithm>
#include <tuple>
#include <vector>

#include "util/byte_stream.hpp"

namespace thermosed::particles {

double& TangentialHistory::touch(const Key& k) {
  Entry& e = springs_[k];
  e.sweep = sweep_;
  return e.spring;
}

void TangentialHistory::endSweep() {
  std::erase_if(springs_, [this](const auto& kv) { return kv.second.sweep != sweep_; });
}

const double* TangentialHistory::findPair(long lower_id, long higher_id) const {
  auto it = springs_.find(Key{lower_id, higher_id, -1});
  return it == springs_.end() ? nullptr : &it->second.spring;
}

const double* TangentialHistory::findWall(long id, Wall w) const {
  auto it = springs_.find(Key{id, 0, static_cast<int>(w)});
  return it == springs_.end() ? nullptr : &it->second.spring;
}

void TangentialHistory::save(ByteWriter& out) const {
  // Sorted by key, so that the same springs always give the same bytes.
  std::vector<std::pair<Key, Entry>> items(springs_.begin(), springs_.end());
  std::sort(items.begin(), items.end(), [](const auto& x, const auto& y) {
    return std::tie(x.first.a, x.first.b, x.first.wall) < std::tie(y.first.a, y.first.b, y.first.wall);
  });
  out.write(static_cast<std::uint64_t>(sweep_));
  out.write(static_cast<std::uint64_t>(items.size()));
  for (const auto& [k, e] : items) {
    out.write(static_cast<std::int64_t>(k.a));
    out.write(static_cast<std::int64_t>(k.b));
    out.write(static_cast<std::int32_t>(k.wall));
    out.write(e.spring);
    out.write(static_cast<std::uint64_t>(e.sweep));
  }
}

void TangentialHistory::load(ByteReader& in) {
  std::unordered_map<Key, Entry, KeyHash> springs;
  const auto sweep = in.read<std::uint64_t>();
  const auto n = in.read<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) {
    Key k;
    k.a = static_cast<long>(in.read<std::int64_t>());
    k.b = static_cast<long>(in.read<std::int64_t>());
    k.wall = in.read<std::int32_t>();
    Entry e;
    e.spring = in.read<double>();
    e.sweep = in.read<std::uint64_t>();
    springs[k] = e;
  }
  springs_ = std::move(springs);
  sweep_ = sweep;
}

}  // namespace thermosed::particles
