// Particles from a case file: the [particles] defaults, [[particle]] entries, the regular
// and random generators, and the start checks (inside the box, no overlaps).
#include <gtest/gtest.h>

#include <cmath>

#include "input/case_file.hpp"
#include "particles/particle_case_table.hpp"

using namespace thermosed;
using namespace thermosed::particles;

namespace {

const CaseSchema kSchema{{particlesCaseTable(), particleCaseTable()}};

std::string box(int nx, int ny, const std::string& dx = "") {
  return "[case]\nname = \"p\"\n[domain]\nnx = " + std::to_string(nx) + "\nny = " + std::to_string(ny) + "\n" +
         (dx.empty() ? std::string("[fluid]\nunits = \"lattice\"\ntau = 0.8\n")
                     : "dx = " + dx + "\n[fluid]\nunits = \"physical\"\nviscosity = 1e-6\ntau = 0.8\n");
}

const ParticleList& particlesOf(const CaseSpec& spec) { return *spec.extensions.find<ParticleList>(); }

std::string errorOf(const std::string& text) {
  try {
    parseCaseText(text, "p.toml", {}, kSchema);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParticleTable, DefaultsApplyAndEntriesOverride) {
  const CaseSpec spec = parseCaseText(box(100, 200) + R"(
[particles]
diameter = 10
density_ratio = 1.5
gravity = [0, -1e-5]
[[particle]]
position = [50, 150]
[[particle]]
position = [30, 100]
diameter = 16
density_ratio = 1.01
)",
                                      "p.toml", {}, kSchema);
  const ParticleList& l = particlesOf(spec);
  ASSERT_EQ(l.particles.size(), 2u);
  EXPECT_DOUBLE_EQ(l.particles[0].diameter, 10.0);
  EXPECT_DOUBLE_EQ(l.particles[0].density_ratio, 1.5);
  EXPECT_DOUBLE_EQ(l.particles[1].diameter, 16.0);
  EXPECT_DOUBLE_EQ(l.particles[1].density_ratio, 1.01);
  EXPECT_EQ(l.particles[1].origin, "particle[1]");
  EXPECT_TRUE(l.gravity_given);
  EXPECT_DOUBLE_EQ(l.gravity.y(), -1e-5);
}

TEST(ParticleTable, PhysicalPositionsInTheFrameOfTheExports) {
  // dx = 1e-4 m, node (i, j) at (i dx, j dx) as in the VTK files: a centre at (1 cm, 4 cm)
  // is node (100, 400); a diameter of 0.25 cm is 25 nodes.
  const CaseSpec spec = parseCaseText(box(200, 600, "1e-4") + R"(
[[particle]]
position = [1.0e-2, 4.0e-2]
diameter = 0.25e-2
)",
                                      "p.toml", {}, kSchema);
  const ParticleSpec& p = particlesOf(spec).particles.at(0);
  EXPECT_NEAR(p.position.x(), 100.0, 1e-9);
  EXPECT_NEAR(p.position.y(), 400.0, 1e-9);
  EXPECT_NEAR(p.diameter, 25.0, 1e-9);
}

TEST(ParticleTable, RegularArrayUnderTheLid) {
  // 4 x 3 discs, d = 10, pitch 14, centred horizontally, surfaces 2 nodes below the top
  // (the top wall lies at ny - 1/2 = 99.5): top row centres at 99.5 - 2 - 5 = 92.5.
  const CaseSpec spec = parseCaseText(box(80, 100) + R"(
[particles]
diameter = 10
[[particles.array]]
count = [4, 3]
pitch = 14
top_gap = 2
)",
                                      "p.toml", {}, kSchema);
  const auto& ps = particlesOf(spec).particles;
  ASSERT_EQ(ps.size(), 12u);
  EXPECT_NEAR(ps.back().position.y(), 92.5, 1e-12);
  EXPECT_NEAR(ps.front().position.y(), 92.5 - 2 * 14, 1e-12);
  // Centred: the mean x is the box centre (nx - 1) / 2.
  double xm = 0.0;
  for (const auto& p : ps) xm += p.position.x() / ps.size();
  EXPECT_NEAR(xm, 39.5, 1e-12);
  EXPECT_EQ(ps[5].origin, "particles.array[0]");
  EXPECT_EQ(ps[5].index_in_origin, 5);
  EXPECT_NE(errorOf(box(80, 100) + "[particles]\ndiameter = 10\n[[particles.array]]\ncount = [2, 2]\npitch = 8\n"
                                   "top_gap = 2\n")
                .find("pitch"),
            std::string::npos);
}

TEST(ParticleTable, RandomPackingKeepsItsGapAndRepeatsForASeed) {
  const std::vector<Eigen::Vector2d> a = randomPacking(200, 6.0, 1.0, {4, 4}, {196, 196}, 7);
  const std::vector<Eigen::Vector2d> b = randomPacking(200, 6.0, 1.0, {4, 4}, {196, 196}, 7);
  const std::vector<Eigen::Vector2d> c = randomPacking(200, 6.0, 1.0, {4, 4}, {196, 196}, 8);
  ASSERT_EQ(a.size(), 200u);
  double closest = 1e300;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j) closest = std::min(closest, (a[i] - a[j]).norm());
  EXPECT_GE(closest, 7.0);  // d + min_gap
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // 2000 discs of d = 6 cannot fit into a 200 x 200 box at gap 1 (area fraction 1.4).
  EXPECT_THROW(randomPacking(2000, 6.0, 1.0, {4, 4}, {196, 196}, 7), std::runtime_error);
}

TEST(ParticleTable, RandomGeneratorFromTheCase) {
  const CaseSpec spec = parseCaseText(box(120, 120) + R"(
[particles]
diameter = 8
[[particles.random]]
count = 40
min_gap = 2
seed = 3
region = [0, 60, 119, 119]
)",
                                      "p.toml", {}, kSchema);
  const auto& ps = particlesOf(spec).particles;
  ASSERT_EQ(ps.size(), 40u);
  for (const auto& p : ps) {
    EXPECT_GE(p.position.y(), 60.0);
    EXPECT_GE(p.position.x() - 4.0, -0.5 + 2.0 - 1e-12);  // the gap holds at the walls too
  }
}

TEST(ParticleTable, StartChecksNameTheParticle) {
  const std::string base = box(100, 100) + "[particles]\ndiameter = 10\n";
  // Crossing the left wall (at x = -0.5): centre 4 with radius 5.
  const std::string outside = errorOf(base + "[[particle]]\nposition = [50, 50]\n[[particle]]\nposition = [4, 50]\n");
  EXPECT_NE(outside.find("p.toml:"), std::string::npos) << outside;
  EXPECT_NE(outside.find("particle[1].position"), std::string::npos) << outside;
  EXPECT_NE(outside.find("crosses a wall"), std::string::npos) << outside;
  // Two discs 8 apart with d = 10 overlap by 2.
  const std::string overlap = errorOf(base + "[[particle]]\nposition = [50, 50]\n[[particle]]\nposition = [58, 50]\n");
  EXPECT_NE(overlap.find("particle[1] overlaps particle[0] by 2 nodes"), std::string::npos) << overlap;
  // A Neumann particle without a flux; a thermal particle without [heat].
  EXPECT_NE(errorOf(base + "[[particle]]\nposition = [50, 50]\nthermal = \"dirichlet\"\n").find("[heat]"),
            std::string::npos);
  EXPECT_NE(errorOf(base + "[[particle]]\nposition = [50, 50]\ncolour = 1\n").find("unknown key"), std::string::npos);
}
