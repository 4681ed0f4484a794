#pragma once
// Candidate contacts by a cell list: a uniform grid of cells at least as wide as the
// largest interaction distance, so that a disc interacts only with discs in its own and
// the 8 neighbouring cells. O(N) per search for a bounded density.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "particles/dem_domain.hpp"

namespace thermosed::particles {

// Discs i < j (indices into the arrays) with centre distance d < R_i + R_j + gap.
struct PairCandidate {
  int i = 0, j = 0;
  Eigen::Vector2d separation;  // X_j - X_i, minimum image in periodic directions
};
// Disc i closer to wall w than R_i + gap.
struct WallCandidate {
  int i = 0;
  Wall wall = Wall::Left;
  double distance = 0.0;  // centre-wall distance h
};

class ContactSearch {
 public:
  // Finds the candidates for the given discs. pair_gap and wall_gap are the interaction
  // gaps beyond touching (interactionGap() of the law, >= 0). Throws
  // std::invalid_argument when a periodic box is shorter than twice the cut-off (the
  // minimum image would be ambiguous).
  void search(const DemDomain& domain, std::span<const Eigen::Vector2d> position, std::span<const double> radius,
              double pair_gap, double wall_gap);

  const std::vector<PairCandidate>& pairs() const { return pairs_; }
  const std::vector<WallCandidate>& walls() const { return walls_; }
  Eigen::Vector2i cells() const { return {cells_x_, cells_y_}; }

 private:
  int cellOf(const DemDomain& domain, const Eigen::Vector2d& p) const;
  void buildNeighbourCells(const DemDomain& domain);

  int cells_x_ = 0, cells_y_ = 0;
  bool periodic_x_ = false, periodic_y_ = false;
  Eigen::Vector2d cell_size_{1.0, 1.0};
  std::vector<int> cell_start_, cell_of_disc_, next_slot_, sorted_;  // counting sort of the discs by cell
  std::vector<int> neighbours_;                          // 9 per cell, duplicates as -1
  std::vector<PairCandidate> pairs_;
  std::vector<WallCandidate> walls_;
};

// O(N^2) reference for tests: the same pairs, in any order.
std::vector<PairCandidate> bruteForcePairs(const DemDomain& domain, std::span<const Eigen::Vector2d> position,
                                           std::span<const double> radius, double pair_gap);

}  // namespace thermosed::particles
