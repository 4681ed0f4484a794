#include "particles/contact_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace thermosed::particles {

int ContactSearch::cellOf(const DemDomain& domain, const Eigen::Vector2d& p) const {
  // Discs outside a non-periodic box are clamped into the edge cells; clamping moves no
  // two discs more than one cell apart, so the 3x3 neighbourhood still holds every partner.
  const Eigen::Vector2d q = domain.wrap(p);
  const int cx = std::clamp(static_cast<int>(std::floor((q.x() - domain.lo.x()) / cell_size_.x())), 0, cells_x_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor((q.y() - domain.lo.y()) / cell_size_.y())), 0, cells_y_ - 1);
  return cy * cells_x_ + cx;
}

void ContactSearch::buildNeighbourCells(const DemDomain& domain) {
  // With fewer than 3 cells across a periodic box two offsets reach the same cell; each
  // neighbour is kept once so that no pair is found twice.
  neighbours_.assign(9 * static_cast<std::size_t>(cells_x_) * cells_y_, -1);
  for (int cy = 0; cy < cells_y_; ++cy)
    for (int cx = 0; cx < cells_x_; ++cx) {
      int* out = &neighbours_[9 * static_cast<std::size_t>(cy * cells_x_ + cx)];
      int count = 0;
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          int nx = cx + ox, ny = cy + oy;
          if (domain.periodic_x) nx = (nx + cells_x_) % cells_x_;
          if (domain.periodic_y) ny = (ny + cells_y_) % cells_y_;
          if (nx < 0 || nx >= cells_x_ || ny < 0 || ny >= cells_y_) continue;
          const int c = ny * cells_x_ + nx;
          if (std::find(out, out + count, c) == out + count) out[count++] = c;
        }
    }
}

void ContactSearch::search(const DemDomain& domain, std::span<const Eigen::Vector2d> position,
                           std::span<const double> radius, double pair_gap, double wall_gap) {
  const int n = static_cast<int>(position.size());
  pairs_.clear();
  walls_.clear();
  if (n == 0) return;
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const double cutoff = 2.0 * r_max + pair_gap;
  const Eigen::Vector2d L = domain.length();
  if ((domain.periodic_x && cutoff > 0.5 * L.x()) || (domain.periodic_y && cutoff > 0.5 * L.y()))
    throw std::invalid_argument("contact search: a periodic box must be longer than twice the interaction cut-off");

  const int new_x = std::max(1, static_cast<int>(std::floor(L.x() / cutoff)));
  const int new_y = std::max(1, static_cast<int>(std::floor(L.y() / cutoff)));
  const bool same_grid = new_x == cells_x_ && new_y == cells_y_ && domain.periodic_x == periodic_x_ &&
                         domain.periodic_y == periodic_y_ && !neighbours_.empty();
  if (!same_grid) {
    cells_x_ = new_x;
    cells_y_ = new_y;
    periodic_x_ = domain.periodic_x;
    periodic_y_ = domain.periodic_y;
    cell_size_ = {L.x() / cells_x_, L.y() / cells_y_};
    buildNeighbourCells(domain);
  }

  const int n_cells = cells_x_ * cells_y_;
  cell_start_.assign(n_cells + 1, 0);
  cell_of_disc_.resize(n);
  for (int i = 0; i < n; ++i) {
    cell_of_disc_[i] = cellOf(domain, position[i]);
    ++cell_start_[cell_of_disc_[i] + 1];
  }
  for (int c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  next_slot_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) sorted_[next_slot_[cell_of_disc_[i]]++] = i;

  for (int i = 0; i < n; ++i) {
    const int* nb = &neighbours_[9 * static_cast<std::size_t>(cell_of_disc_[i])];
    for (int k = 0; k < 9 && nb[k] >= 0; ++k)
      for (int s = cell_start_[nb[k]]; s < cell_start_[nb[k] + 1]; ++s) {
        const int j = sorted_[s];
        if (j <= i) continue;
        const Eigen::Vector2d sep = domain.separation(position[i], position[j]);
        const double reach = radius[i] + radius[j] + pair_gap;
        if (sep.squaredNorm() < reach * reach) pairs_.push_back({i, j, sep});
      }
  }

  for (int w = 0; w < 4; ++w) {
    const Wall wall = static_cast<Wall>(w);
    if (!domain.hasWall(wall)) continue;
    for (int i = 0; i < n; ++i) {
      const double h = distanceToWall(domain, wall, position[i]);
      if (h < radius[i] + wall_gap) walls_.push_back({i, wall, h});
    }
  }
}

std::vector<PairCandidate> bruteForcePairs(const DemDomain& domain, std::span<const Eigen::Vector2d> position,
                                           std::span<const double> radius, double pair_gap) {
  std::vector<PairCandidate> out;
  const int n = static_cast<int>(position.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Eigen::Vector2d sep = domain.separation(position[i], position[j]);
      const double reach = radius[i] + radius[j] + pair_gap;
      if (sep.squaredNorm() < reach * reach) out.push_back({i, j, sep});
    }
  return out;
}

}  // namespace thermosed::particles
