#pragma once
// A one-block zlib stream (RFC 1950/1951) built for PNG rows after the "Up" filter, where
// flat areas are long runs of zero bytes and smooth fields are small deltas: zero runs of
// eight bytes or more become distance-1 matches, everything else literals, under Huffman
// codes fitted to this image. No match search: on a 1280x720 frame about half the time of
// libdeflate level 2, for a file about 15% larger (`thermosed bench render` prints both).
#include <cstdint>
#include <string>

namespace thermosed {

// Appends the zlib stream of data[0, size) to `out`. Any input round-trips through inflate.
void zeroRunDeflate(const std::uint8_t* data, std::size_t size, std::string& out);

}  // namespace thermosed
