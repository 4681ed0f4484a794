#include "ibm/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace thermosed::ibm {

namespace {
// Below this many entries (about 30 bodies of D = 40) a parallel region costs more than it
// saves, and on a loaded machine its spinning threads cost far more.
constexpr std::size_t kParallelThreshold = 1 << 16;

int wrap(int i, int n) { return ((i % n) + n) % n; }
}  // namespace

void TransferOperator::build(const std::vector<Eigen::Vector2d>& points, std::size_t spreading_points,
                             const std::vector<DeltaKernel>& kernels, const GridInfo& grid) {
  if (kernels.size() != points.size()) throw std::invalid_argument("transfer operator: one kernel per point");
  spreading_ = std::min(spreading_points, points.size());
  nodes_.clear();
  point_start_.assign(1, 0);
  point_slot_.clear();
  point_weight_.clear();
  std::unordered_map<std::size_t, unsigned> slot_of;
  slot_of.reserve(points.size() * 16);
  double wx[8], wy[8];
  int ix[8], iy[8];
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector2d& p = points[k];
    const DeltaKernel kernel = kernels[k];
    const double R = supportRadius(kernel);
    // Nodes i with |p - i| < R; the tensor-product weights phi(dx) phi(dy) (h = 1).
    int nxs = 0, nys = 0;
    for (int i = static_cast<int>(std::floor(p.x() - R)); i <= static_cast<int>(std::ceil(p.x() + R)); ++i) {
      const double w = deltaWeight(kernel, p.x() - i);
      if (w <= 0.0) continue;
      int ii = i;
      if (grid.periodic_x) ii = wrap(i, grid.nx);
      else if (i < 0 || i >= grid.nx) continue;
      ix[nxs] = ii;
      wx[nxs++] = w;
    }
    for (int j = static_cast<int>(std::floor(p.y() - R)); j <= static_cast<int>(std::ceil(p.y() + R)); ++j) {
      const double w = deltaWeight(kernel, p.y() - j);
      if (w <= 0.0) continue;
      int jj = j;
      if (grid.periodic_y) jj = wrap(j, grid.ny);
      else if (j < 0 || j >= grid.ny) continue;
      iy[nys] = jj;
      wy[nys++] = w;
    }
    for (int b = 0; b < nys; ++b) {
      for (int a = 0; a < nxs; ++a) {
        const std::size_t node = grid.index(ix[a], iy[b]);
        auto [it, inserted] = slot_of.try_emplace(node, static_cast<unsigned>(nodes_.size()));
        if (inserted) nodes_.push_back(node);
        point_slot_.push_back(it->second);
        point_weight_.push_back(wx[a] * wy[b]);
      }
    }
    point_start_.push_back(point_slot_.size());
  }

  // Transpose the spreading points' rows: node -> (point, weight).
  node_start_.assign(nodes_.size() + 1, 0);
  const std::size_t spread_entries = point_start_[spreading_];
  for (std::size_t e = 0; e < spread_entries; ++e) ++node_start_[point_slot_[e] + 1];
  for (std::size_t s = 0; s < nodes_.size(); ++s) node_start_[s + 1] += node_start_[s];
  node_point_.assign(spread_entries, 0);
  node_weight_.assign(spread_entries, 0.0);
  std::vector<std::size_t> fill(node_start_.begin(), node_start_.end() - 1);
  for (std::size_t k = 0; k < spreading_; ++k) {
    for (std::size_t e = point_start_[k]; e < point_start_[k + 1]; ++e) {
      const std::size_t pos = fill[point_slot_[e]]++;
      node_point_[pos] = static_cast<unsigned>(k);
      node_weight_[pos] = point_weight_[e];
    }
  }
}

void TransferOperator::interpolate(const double* band, double* out, std::size_t begin, std::size_t end) const {
  const long b = static_cast<long>(begin), e = static_cast<long>(end);
#pragma omp parallel for schedule(static) if (point_start_[end] - point_start_[begin] > kParallelThreshold)
  for (long k = b; k < e; ++k) {
    double s = 0.0;
    for (std::size_t q = point_start_[k]; q < point_start_[k + 1]; ++q) s += point_weight_[q] * band[point_slot_[q]];
    out[k] = s;
  }
}

void TransferOperator::spread(const double* values, double* band) const {
  const long n = static_cast<long>(nodes_.size());
#pragma omp parallel for schedule(static) if (node_point_.size() > kParallelThreshold)
  for (long s = 0; s < n; ++s) {
    double acc = 0.0;
    for (std::size_t q = node_start_[s]; q < node_start_[s + 1]; ++q) acc += node_weight_[q] * values[node_point_[q]];
    band[s] = acc;
  }
}

double TransferOperator::weightSum(std::size_t k) const {
  double s = 0.0;
  for (std::size_t q = point_start_[k]; q < point_start_[k + 1]; ++q) s += point_weight_[q];
  return s;
}

}  // namespace thermosed::ibm
