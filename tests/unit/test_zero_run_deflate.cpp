// The zero-run deflater against zlib's own inflate: whatever goes in comes back out.
#ifdef THERMOSED_WITH_RENDER
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "render/zero_run_deflate.hpp"

using namespace thermosed;

namespace {

std::vector<std::uint8_t> inflateAll(const std::string& stream, std::size_t expected_size) {
  std::vector<std::uint8_t> out(expected_size + 16);
  uLongf size = static_cast<uLongf>(out.size());
  const int rc = uncompress(out.data(), &size, reinterpret_cast<const Bytef*>(stream.data()),
                            static_cast<uLong>(stream.size()));
  EXPECT_EQ(rc, Z_OK) << "zlib uncompress";
  out.resize(size);
  return out;
}

void roundTrip(const std::vector<std::uint8_t>& data, const char* what) {
  std::string stream;
  zeroRunDeflate(data.data(), data.size(), stream);
  EXPECT_EQ(inflateAll(stream, data.size()), data) << what;  // also checks zlib's Adler-32
}

}  // namespace

TEST(ZeroRunDeflate, RoundTripsThroughZlib) {
  roundTrip({}, "empty");
  roundTrip({7}, "one byte");
  roundTrip(std::vector<std::uint8_t>(100000, 0), "all zeros");
  std::mt19937 rng(42);
  std::vector<std::uint8_t> noise(70000);
  for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
  roundTrip(noise, "random bytes: every literal used");
  // Zero runs of every length around the match limits (3, 258, 259, 260, 516 ...) between
  // small deltas, as in Up-filtered image rows.
  std::vector<std::uint8_t> runs;
  for (int n = 1; n < 600; ++n) {
    runs.insert(runs.end(), static_cast<std::size_t>(n), 0);
    runs.push_back(static_cast<std::uint8_t>(n % 3 == 0 ? 1 : 255));
  }
  roundTrip(runs, "runs of 1-599 zeros");
}

TEST(ZeroRunDeflate, PacksAFlatImageFarBelowItsSize) {
  // 1280x720 RGB after the Up filter: a flat background is all zeros but for the filter
  // byte of each row. Zero runs cost a few bits per 258 bytes.
  std::vector<std::uint8_t> rows(720 * (1280 * 3 + 1), 0);
  for (int y = 1; y < 720; ++y) rows[static_cast<std::size_t>(y) * (1280 * 3 + 1)] = 2;
  std::string stream;
  zeroRunDeflate(rows.data(), rows.size(), stream);
  EXPECT_EQ(inflateAll(stream, rows.size()), rows);
  EXPECT_LT(stream.size(), rows.size() / 100);
}
#endif  // THERMOSED_WITH_RENDER
