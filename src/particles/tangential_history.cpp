#include "particles/tangential_history.hpp"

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

}  // namespace thermosed::particles
