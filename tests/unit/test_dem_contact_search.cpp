// The cell list must find exactly the pairs an O(N^2) search finds, each once with i < j,
// in closed and periodic boxes, and the wall candidates by their distance.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

#include "particles/contact_search.hpp"

using namespace thermosed::particles;

namespace {

struct Cloud {
  std::vector<Eigen::Vector2d> position;
  std::vector<double> radius;
};

// 300 discs of radii 1-4 at random in a 160 x 120 box: ~ a few hundred close pairs.
Cloud randomCloud(const DemDomain& d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(d.lo.x(), d.hi.x()), uy(d.lo.y(), d.hi.y()), ur(1.0, 4.0);
  Cloud c;
  for (int k = 0; k < 300; ++k) {
    c.position.emplace_back(ux(rng), uy(rng));
    c.radius.push_back(ur(rng));
  }
  return c;
}

std::set<std::pair<int, int>> pairSet(const std::vector<PairCandidate>& pairs) {
  std::set<std::pair<int, int>> s;
  for (const PairCandidate& p : pairs) {
    EXPECT_LT(p.i, p.j);
    EXPECT_TRUE(s.insert({p.i, p.j}).second) << "pair " << p.i << "," << p.j << " found twice";
  }
  return s;
}

void expectSameAsBruteForce(const DemDomain& domain, unsigned seed) {
  const Cloud c = randomCloud(domain, seed);
  const double gap = 1.5;
  ContactSearch search;
  search.search(domain, c.position, c.radius, gap, 0.5 * gap);
  const auto found = pairSet(search.pairs());
  const auto expected = pairSet(bruteForcePairs(domain, c.position, c.radius, gap));
  EXPECT_GT(expected.size(), 50u);  // the test is not vacuous
  EXPECT_EQ(found, expected);
  // Separations are the minimum images.
  for (const PairCandidate& p : search.pairs())
    EXPECT_NEAR((p.separation - domain.separation(c.position[p.i], c.position[p.j])).norm(), 0.0, 1e-12);
  // Wall candidates: exactly the discs within R + gap/2 of a wall.
  std::set<std::pair<int, int>> walls_found, walls_expected;
  for (const WallCandidate& w : search.walls()) walls_found.insert({w.i, static_cast<int>(w.wall)});
  for (int i = 0; i < static_cast<int>(c.radius.size()); ++i)
    for (int w = 0; w < 4; ++w)
      if (domain.hasWall(static_cast<Wall>(w)) &&
          distanceToWall(domain, static_cast<Wall>(w), c.position[i]) < c.radius[i] + 0.5 * gap)
        walls_expected.insert({i, w});
  EXPECT_EQ(walls_found, walls_expected);
}

TEST(DemCellList, SamePairsAsBruteForceInAClosedBox) {
  expectSameAsBruteForce(closedBox({0.0, 0.0}, {160.0, 120.0}), 1);
}

TEST(DemCellList, SamePairsAsBruteForcePeriodicX) {
  DemDomain d;
  d.lo = {-10.0, 0.0};
  d.hi = {150.0, 120.0};
  d.periodic_x = true;
  d.walls = {false, false, true, true};
  expectSameAsBruteForce(d, 2);
  expectSameAsBruteForce(d, 3);
}

TEST(DemCellList, SamePairsAsBruteForcePeriodicXAndY) {
  DemDomain d;
  d.lo = {0.0, 0.0};
  d.hi = {160.0, 120.0};
  d.periodic_x = d.periodic_y = true;
  expectSameAsBruteForce(d, 4);
}

TEST(DemCellList, NarrowPeriodicBoxWithTwoCellsFindsEachPairOnce) {
  // 2 cells across: the -1 and +1 neighbours are the same cell and must not count twice.
  DemDomain d;
  d.lo = {0.0, 0.0};
  d.hi = {24.0, 120.0};
  d.periodic_x = true;
  const Cloud c = randomCloud(d, 5);
  ContactSearch search;
  search.search(d, c.position, c.radius, 1.5, 0.75);
  EXPECT_EQ(search.cells().x(), 2);
  EXPECT_EQ(pairSet(search.pairs()), pairSet(bruteForcePairs(d, c.position, c.radius, 1.5)));
}

}  // namespace
