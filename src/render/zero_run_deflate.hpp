#pragma once
// A one-block zlib stream (RFC 1950/1951) built for PNG rows after the "Up" filter, where
// flat areas are long runs of zero bytes and smooth fields are small deltas: zero runs of
// eight bytes or more become distance-1 matches, everything else literals, under Huffman
// codes fitted to this image. No match search, hence about twice as fast as libdeflate's
// fastest levels on a 1280x720 frame, with files of similar size (frames of a smooth
// field with labels: see the benchmark in tests/unit/test_zero_run_deflate.cpp).
#include <cstdint>
#include <string>

namespace thermosed {

// Appends the zlib stream of data[0, size) to `out`. Any input round-trips through inflate.
void zeroRunDeflate(const std::uint8_t* data, std::size_t size, std::string& out);

}  // namespace thermosed
