#include "render/zero_run_deflate.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <queue>
#include <vector>

namespace thermosed {
namespace {

constexpr int kLitLen = 286;  // literals 0-255, end of block 256, lengths 257-285
constexpr int kEndOfBlock = 256;
constexpr std::size_t kMinRun = 8;  // zero runs are found a word (8 bytes) at a time

// RFC 1951 3.2.5: length codes 257.. with their base lengths and extra bits.
constexpr std::array<int, 29> kLengthBase = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                             31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<int, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                              2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};

int lengthCode(int length) {  // index into kLengthBase for a match length 3..258
  return static_cast<int>(std::upper_bound(kLengthBase.begin(), kLengthBase.end(), length) - kLengthBase.begin()) -
         1;
}

// Huffman code lengths for `freq`, none longer than `limit` (frequencies are halved until
// the tree fits, which keeps the code complete). Unused symbols get length 0; a lone used
// symbol is paired with a dummy so that the code stays complete, as inflate requires.
std::vector<int> codeLengths(std::vector<std::uint64_t> freq, int limit) {
  const int n = static_cast<int>(freq.size());
  int used = 0;
  for (auto f : freq) used += f > 0;
  if (used < 2)
    for (int s = 0; s < n && used < 2; ++s)
      if (freq[s] == 0) freq[s] = 1, ++used;
  for (;;) {
    using Node = std::pair<std::uint64_t, int>;  // weight, node id (leaves are 0..n-1)
    std::priority_queue<Node, std::vector<Node>, std::greater<>> heap;
    std::vector<int> parent(2 * n, -1);
    for (int s = 0; s < n; ++s)
      if (freq[s] > 0) heap.push({freq[s], s});
    int next = n;
    while (heap.size() > 1) {
      const Node a = heap.top();
      heap.pop();
      const Node b = heap.top();
      heap.pop();
      parent[a.second] = parent[b.second] = next;
      heap.push({a.first + b.first, next++});
    }
    std::vector<int> depth(2 * n, 0), lengths(n, 0);
    for (int id = next - 2; id >= 0; --id)
      if (parent[id] >= 0) depth[id] = depth[parent[id]] + 1;
    int longest = 0;
    for (int s = 0; s < n; ++s)
      if (freq[s] > 0) lengths[s] = depth[s], longest = std::max(longest, depth[s]);
    if (longest <= limit) return lengths;
    for (auto& f : freq)
      if (f > 0) f = (f + 1) / 2;
  }
}

// Canonical codes (RFC 1951 3.2.2), bit-reversed for the LSB-first stream.
std::vector<std::uint32_t> canonicalCodes(const std::vector<int>& lengths) {
  int max_len = 0;
  for (int l : lengths) max_len = std::max(max_len, l);
  std::vector<int> count(max_len + 1, 0), next(max_len + 2, 0);
  for (int l : lengths)
    if (l) ++count[l];
  for (int bits = 1, code = 0; bits <= max_len; ++bits) {
    code = (code + count[bits - 1]) << 1;
    next[bits] = code;
  }
  std::vector<std::uint32_t> codes(lengths.size(), 0);
  for (size_t s = 0; s < lengths.size(); ++s) {
    const int l = lengths[s];
    if (!l) continue;
    std::uint32_t c = static_cast<std::uint32_t>(next[l]++), reversed = 0;
    for (int b = 0; b < l; ++b, c >>= 1) reversed = (reversed << 1) | (c & 1);
    codes[s] = reversed;
  }
  return codes;
}

class BitWriter {
 public:
  explicit BitWriter(std::string& out) : out_(out) {}
  void put(std::uint32_t bits, int count) {  // count <= 32
    buffer_ |= static_cast<std::uint64_t>(bits) << filled_;
    filled_ += count;
    if (filled_ >= 32) {
      const std::uint32_t word = static_cast<std::uint32_t>(buffer_);
      char bytes[4] = {char(word), char(word >> 8), char(word >> 16), char(word >> 24)};
      out_.append(bytes, 4);
      buffer_ >>= 32;
      filled_ -= 32;
    }
  }
  void flush() {  // to a whole byte
    while (filled_ > 0) {
      out_.push_back(static_cast<char>(buffer_ & 0xff));
      buffer_ >>= 8;
      filled_ = std::max(0, filled_ - 8);
    }
  }

 private:
  std::string& out_;
  std::uint64_t buffer_ = 0;
  int filled_ = 0;
};

bool zeroWord(const std::uint8_t* p) {
  std::uint64_t w;
  std::memcpy(&w, p, 8);
  return w == 0;
}

// Walks the input as literals and zero runs (a literal 0, then distance-1 matches for the
// rest), calling literal(byte) and match(length) in stream order.
template <class Literal, class Match>
void tokens(const std::uint8_t* data, std::size_t size, Literal&& literal, Match&& match) {
  std::size_t i = 0;
  while (i < size) {
    if (i + kMinRun <= size && zeroWord(data + i)) {
      std::size_t end = i + 8;
      while (end + 8 <= size && zeroWord(data + end)) end += 8;
      while (end < size && data[end] == 0) ++end;
      literal(0);
      std::size_t rest = end - i - 1;
      while (rest >= 3) {
        std::size_t length = std::min<std::size_t>(rest, 258);
        if (rest - length > 0 && rest - length < 3) length = rest - 3;  // leave a codable remainder
        match(static_cast<int>(length));
        rest -= length;
      }
      for (; rest > 0; --rest) literal(0);
      i = end;
    } else {
      const std::size_t stop = std::min(size, i + 8);
      for (; i < stop; ++i) literal(data[i]);
    }
  }
}

}  // namespace

void zeroRunDeflate(const std::uint8_t* data, std::size_t size, std::string& out) {
  std::vector<std::uint64_t> freq(kLitLen, 0);
  tokens(
      data, size, [&](int byte) { ++freq[byte]; }, [&](int length) { ++freq[257 + lengthCode(length)]; });
  freq[kEndOfBlock] = 1;
  const std::vector<int> lit_lengths = codeLengths(freq, 15);
  const std::vector<std::uint32_t> lit_codes = canonicalCodes(lit_lengths);
  // One distance code (0: distance 1) of one bit: an incomplete code inflate accepts.
  const std::vector<int> dist_lengths = {1};

  // The code lengths of both alphabets, sent plainly under a code-length code (0-15 only).
  std::vector<int> all_lengths(lit_lengths);
  all_lengths.insert(all_lengths.end(), dist_lengths.begin(), dist_lengths.end());
  std::vector<std::uint64_t> cl_freq(19, 0);
  for (int l : all_lengths) ++cl_freq[l];
  const std::vector<int> cl_lengths = codeLengths(cl_freq, 7);
  const std::vector<std::uint32_t> cl_codes = canonicalCodes(cl_lengths);
  static constexpr int kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  int hclen = 19;
  while (hclen > 4 && cl_lengths[kOrder[hclen - 1]] == 0) --hclen;

  out.push_back(static_cast<char>(0x78));  // zlib: deflate, 32 K window
  out.push_back(static_cast<char>(0x01));  // fastest compression, no dictionary; (0x7801 % 31 == 0)
  BitWriter bits(out);
  bits.put(1, 1);  // final block
  bits.put(2, 2);  // dynamic Huffman codes
  bits.put(kLitLen - 257, 5);
  bits.put(static_cast<std::uint32_t>(dist_lengths.size()) - 1, 5);
  bits.put(static_cast<std::uint32_t>(hclen - 4), 4);
  for (int k = 0; k < hclen; ++k) bits.put(static_cast<std::uint32_t>(cl_lengths[kOrder[k]]), 3);
  for (int l : all_lengths) bits.put(cl_codes[l], cl_lengths[l]);
  tokens(
      data, size, [&](int byte) { bits.put(lit_codes[byte], lit_lengths[byte]); },
      [&](int length) {
        const int code = lengthCode(length);
        bits.put(lit_codes[257 + code], lit_lengths[257 + code]);
        if (kLengthExtra[code]) bits.put(static_cast<std::uint32_t>(length - kLengthBase[code]), kLengthExtra[code]);
        bits.put(0, 1);  // distance code 0: distance 1
      });
  bits.put(lit_codes[kEndOfBlock], lit_lengths[kEndOfBlock]);
  bits.flush();
  const std::uint32_t adler = libdeflate_adler32(1, data, size);
  const char tail[4] = {char(adler >> 24), char(adler >> 16), char(adler >> 8), char(adler)};
  out.append(tail, 4);
}

}  // namespace thermosed
