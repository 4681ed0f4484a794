// ByteWriter/ByteReader: every type comes back bit for bit, and every way of reading a
// stream wrongly (past its end, as another type, length or section) throws and says so.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "util/byte_stream.hpp"

using namespace thermosed;

namespace {

// The message of the std::runtime_error that `action` throws; fails the test if none.
template <class Action>
std::string errorOf(Action&& action) {
  try {
    action();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a std::runtime_error";
  return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

enum class Colour : std::uint16_t { Red = 7, Blue = 40000 };

struct Pair {
  std::int32_t a;
  double b;
};

}  // namespace

TEST(ByteStream, RoundTripsEveryScalarType) {
  const float float_nan = std::bit_cast<float>(0x7fc01234u);  // a NaN with a payload
  const double double_nan = std::bit_cast<double>(0x7ff8000000abcdefull);
  ByteWriter w;
  w.write(true);
  w.write(false);
  w.write(std::numeric_limits<std::int8_t>::min());
  w.write(std::numeric_limits<std::uint8_t>::max());
  w.write(std::numeric_limits<std::int16_t>::min());
  w.write(std::numeric_limits<std::uint16_t>::max());
  w.write(std::numeric_limits<std::int32_t>::min());
  w.write(std::numeric_limits<std::uint32_t>::max());
  w.write(std::numeric_limits<std::int64_t>::min());
  w.write(std::numeric_limits<std::uint64_t>::max());
  w.write(-0.0f);
  w.write(std::numeric_limits<float>::denorm_min());
  w.write(float_nan);
  w.write(-0.0);
  w.write(std::numeric_limits<double>::denorm_min());
  w.write(-std::numeric_limits<double>::infinity());
  w.write(double_nan);
  w.write(Colour::Blue);
  w.write(Pair{-3, 0.1});

  ByteReader r(w.bytes());
  EXPECT_TRUE(r.read<bool>());
  EXPECT_FALSE(r.read<bool>());
  EXPECT_EQ(r.read<std::int8_t>(), std::numeric_limits<std::int8_t>::min());
  EXPECT_EQ(r.read<std::uint8_t>(), std::numeric_limits<std::uint8_t>::max());
  EXPECT_EQ(r.read<std::int16_t>(), std::numeric_limits<std::int16_t>::min());
  EXPECT_EQ(r.read<std::uint16_t>(), std::numeric_limits<std::uint16_t>::max());
  EXPECT_EQ(r.read<std::int32_t>(), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(r.read<std::uint32_t>(), std::numeric_limits<std::uint32_t>::max());
  EXPECT_EQ(r.read<std::int64_t>(), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(r.read<std::uint64_t>(), std::numeric_limits<std::uint64_t>::max());
  // Bit patterns, not values: -0 == 0 and NaN != NaN would hide a lossy round trip.
  EXPECT_EQ(std::bit_cast<std::uint32_t>(r.read<float>()), std::bit_cast<std::uint32_t>(-0.0f));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(r.read<float>()),
            std::bit_cast<std::uint32_t>(std::numeric_limits<float>::denorm_min()));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(r.read<float>()), std::bit_cast<std::uint32_t>(float_nan));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(r.read<double>()), std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(r.read<double>()),
            std::bit_cast<std::uint64_t>(std::numeric_limits<double>::denorm_min()));
  EXPECT_EQ(r.read<double>(), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(std::bit_cast<std::uint64_t>(r.read<double>()), std::bit_cast<std::uint64_t>(double_nan));
  EXPECT_EQ(r.read<Colour>(), Colour::Blue);
  const Pair p = r.read<Pair>();
  EXPECT_EQ(p.a, -3);
  EXPECT_EQ(p.b, 0.1);
  EXPECT_TRUE(r.atEnd());
}

TEST(ByteStream, RoundTripsStrings) {
  const std::string with_nul("a\0b", 3), utf8 = "\xc2\xb0" "C";
  ByteWriter w;
  w.writeString("");
  w.writeString("lattice");
  w.writeString(with_nul);
  w.writeString(utf8);
  ByteReader r(w.bytes());
  EXPECT_EQ(r.readString(), "");
  EXPECT_EQ(r.readString(), "lattice");
  EXPECT_EQ(r.readString(), with_nul);
  EXPECT_EQ(r.readString(), utf8);
  EXPECT_TRUE(r.atEnd());
}

TEST(ByteStream, RoundTripsArraysOfDoublesAndFloats) {
  std::vector<double> doubles;
  std::vector<float> floats;
  for (int k = 0; k < 37; ++k) {
    doubles.push_back(1.0 / (k + 3) - 0.25);
    floats.push_back(static_cast<float>(k) * 0.3f - 5.0f);
  }
  ByteWriter w;
  w.writeArray(doubles);
  w.writeArray(floats);
  w.writeArray(std::vector<double>{});
  w.writeArray(std::span<const double>(doubles).subspan(5, 4));

  ByteReader r(w.bytes());
  EXPECT_EQ(r.readVector<double>(), doubles);
  std::vector<float> floats_back(floats.size());
  r.readInto(std::span(floats_back));
  EXPECT_EQ(floats_back, floats);
  EXPECT_TRUE(r.readVector<double>().empty());
  EXPECT_EQ(r.readVector<double>(), std::vector<double>(doubles.begin() + 5, doubles.begin() + 9));
  EXPECT_TRUE(r.atEnd());
}

TEST(ByteStream, ReadingPastTheEndThrows) {
  ByteWriter w;
  w.write(std::int32_t{5});
  w.writeArray(std::vector<double>(10, 1.0));
  ByteReader r(w.bytes());
  EXPECT_EQ(r.read<std::int32_t>(), 5);
  EXPECT_EQ(r.readVector<double>().size(), 10u);
  EXPECT_TRUE(contains(errorOf([&] { r.read<std::int32_t>(); }), "truncated"));

  // Cut inside the array's elements and inside a plain value.
  const std::vector<std::byte>& bytes = w.bytes();
  ByteReader cut_array{std::span(bytes).first(bytes.size() - 3)};
  cut_array.read<std::int32_t>();
  EXPECT_TRUE(contains(errorOf([&] { cut_array.readVector<double>(); }), "truncated"));
  ByteReader cut_value{std::span(bytes).first(3)};
  EXPECT_TRUE(contains(errorOf([&] { cut_value.read<std::int32_t>(); }), "truncated"));
}

TEST(ByteStream, CorruptArrayLengthThrowsInsteadOfAllocating) {
  ByteWriter w;
  w.writeArray(std::vector<double>(4, 2.0));
  std::vector<std::byte> bytes = w.bytes();
  const std::uint64_t huge = std::uint64_t{1} << 61;
  std::memcpy(bytes.data() + 1, &huge, sizeof huge);  // the length follows the one-byte tag
  ByteReader r(bytes);
  EXPECT_TRUE(contains(errorOf([&] { r.readVector<double>(); }), "truncated"));
}

TEST(ByteStream, TypeMismatchNamesExpectedAndFound) {
  ByteWriter w;
  w.write(1.5);
  w.writeArray(std::vector<double>(3, 0.0));
  w.writeString("x");
  ByteReader r(w.bytes());
  const std::string scalar = errorOf([&] { r.read<float>(); });
  EXPECT_TRUE(contains(scalar, "expected float")) << scalar;
  EXPECT_TRUE(contains(scalar, "found double")) << scalar;

  ByteReader arrays(w.bytes());
  arrays.read<double>();
  const std::string array = errorOf([&] { arrays.readVector<float>(); });
  EXPECT_TRUE(contains(array, "expected array of float")) << array;
  EXPECT_TRUE(contains(array, "found array of double")) << array;

  ByteReader strings(w.bytes());
  strings.read<double>();
  strings.readVector<double>();
  const std::string text = errorOf([&] { strings.read<std::int64_t>(); });
  EXPECT_TRUE(contains(text, "expected int64")) << text;
  EXPECT_TRUE(contains(text, "found string")) << text;
}

TEST(ByteStream, ArrayLengthMismatchNamesBothLengths) {
  ByteWriter w;
  w.writeArray(std::vector<float>(6, 1.0f));
  ByteReader r(w.bytes());
  std::vector<float> out(8);
  const std::string message = errorOf([&] { r.readInto(std::span(out)); });
  EXPECT_TRUE(contains(message, "expected 8")) << message;
  EXPECT_TRUE(contains(message, "found 6")) << message;
}

TEST(ByteStream, SectionsRoundTripAndRefuseAnotherNameOrVersion) {
  ByteWriter w;
  w.beginSection("lattice", 3);
  w.write(std::int32_t{42});
  w.beginSection("ibm", 1);
  ByteReader r(w.bytes());
  r.expectSection("lattice", 3);
  EXPECT_EQ(r.read<std::int32_t>(), 42);
  r.expectSection("ibm", 1);
  EXPECT_TRUE(r.atEnd());

  ByteReader other_name(w.bytes());
  const std::string name = errorOf([&] { other_name.expectSection("dem", 3); });
  EXPECT_TRUE(contains(name, "section 'dem' version 3")) << name;
  EXPECT_TRUE(contains(name, "found section 'lattice' version 3")) << name;

  ByteReader other_version(w.bytes());
  const std::string version = errorOf([&] { other_version.expectSection("lattice", 2); });
  EXPECT_TRUE(contains(version, "section 'lattice' version 2")) << version;
  EXPECT_TRUE(contains(version, "found section 'lattice' version 3")) << version;

  ByteReader not_a_section(w.bytes());
  not_a_section.expectSection("lattice", 3);
  const std::string value = errorOf([&] { not_a_section.expectSection("ibm", 1); });
  EXPECT_TRUE(contains(value, "found int32")) << value;
}

TEST(ByteStream, SectionFromTheOtherByteOrderIsRefused) {
  ByteWriter w;
  w.beginSection("lattice", 1);
  std::vector<std::byte> bytes = w.bytes();
  std::swap(bytes[1], bytes[4]);  // the byte-order mark follows the one-byte tag
  std::swap(bytes[2], bytes[3]);
  ByteReader r(bytes);
  const std::string message = errorOf([&] { r.expectSection("lattice", 1); });
  EXPECT_TRUE(contains(message, "byte order")) << message;
}
