#pragma once
// A typed byte stream for saving a component's state and reading it back exactly.
//
//   ByteWriter w;                      ByteReader r(w.bytes());
//   w.beginSection("lattice", 1);      r.expectSection("lattice", 1);
//   w.write(steps);                    long steps = r.read<long>();
//   w.writeArray(std::span(pops));     r.readInto(std::span(pops));
//
// Every value is preceded by a one-byte tag naming its type (arrays and strings also by
// their length), so a reader that is out of step with the writer stops at the first value
// with a message saying what it expected and what it found, instead of reinterpreting
// bytes. A section header (name + version) lets a component refuse a stream written by a
// different component or by an older layout of itself.
//
// Byte order: native. A stream is meant to be read on the same kind of machine that wrote
// it (a restart, not an archive format); every section header carries a byte-order mark,
// so a stream from a machine of the other byte order is refused rather than misread.
//
// Errors (truncated stream, tag, length, section or version mismatch) throw
// std::runtime_error; the reader's position is then unspecified.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace thermosed {

namespace byte_stream {

enum class Tag : std::uint8_t {
  Bool = 1,
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float,
  Double,
  Raw,      // any other trivially copyable type, followed by its size
  String,   // followed by a length and the characters
  Section,  // followed by the byte-order mark, the name and the version
  ArrayOf = 0x80,  // flag: a length, then that many elements of the tagged type
};

// The tag a value of type T is written with.
template <class T>
constexpr Tag tagFor() {
  if constexpr (std::is_enum_v<T>) {
    return tagFor<std::underlying_type_t<T>>();
  } else if constexpr (std::is_same_v<T, bool>) {
    return Tag::Bool;
  } else if constexpr (std::is_integral_v<T>) {
    constexpr bool s = std::is_signed_v<T>;
    if constexpr (sizeof(T) == 1) return s ? Tag::Int8 : Tag::UInt8;
    else if constexpr (sizeof(T) == 2) return s ? Tag::Int16 : Tag::UInt16;
    else if constexpr (sizeof(T) == 4) return s ? Tag::Int32 : Tag::UInt32;
    else if constexpr (sizeof(T) == 8) return s ? Tag::Int64 : Tag::UInt64;
    else return Tag::Raw;
  } else if constexpr (std::is_same_v<T, float>) {
    return Tag::Float;
  } else if constexpr (std::is_same_v<T, double>) {
    return Tag::Double;
  } else {
    return Tag::Raw;
  }
}

// "double", "array of float", ... for error messages.
std::string tagName(std::uint8_t tag);

}  // namespace byte_stream

class ByteWriter {
 public:
  // A struct goes in as its object representation, padding bytes included (so two
  // streams of equal values may differ in those bytes; reading back is unaffected).
  template <class T>
  void write(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "ByteWriter::write needs a trivially copyable type");
    constexpr byte_stream::Tag tag = byte_stream::tagFor<T>();
    putTag(static_cast<std::uint8_t>(tag));
    if constexpr (tag == byte_stream::Tag::Raw) putRaw(static_cast<std::uint64_t>(sizeof(T)));
    putRaw(value);
  }

  void writeString(std::string_view text);

  // Scalars only (the element tag must say what the elements are).
  template <class T>
  void writeArray(std::span<const T> values) {
    static_assert(byte_stream::tagFor<T>() != byte_stream::Tag::Raw, "arrays of scalar types only");
    putTag(static_cast<std::uint8_t>(byte_stream::tagFor<T>()) | static_cast<std::uint8_t>(byte_stream::Tag::ArrayOf));
    putRaw(static_cast<std::uint64_t>(values.size()));
    putBytes(values.data(), values.size_bytes());
  }
  template <class T>
  void writeArray(std::span<T> values) {
    writeArray(std::span<const T>(values));
  }
  template <class T>
  void writeArray(const std::vector<T>& values) {
    writeArray(std::span<const T>(values));
  }

  // Starts the part of the stream that belongs to one component, in one layout version.
  void beginSection(std::string_view name, std::uint32_t version);

  const std::vector<std::byte>& bytes() const { return bytes_; }
  std::vector<std::byte> release() { return std::move(bytes_); }

 private:
  void putTag(std::uint8_t tag) { putRaw(tag); }
  template <class T>
  void putRaw(const T& value) {
    putBytes(&value, sizeof(T));
  }
  void putBytes(const void* data, std::size_t size);

  std::vector<std::byte> bytes_;
};

// Reads a stream written by ByteWriter. Does not own the bytes: they must outlive it.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> bytes) : bytes_(bytes) {}

  template <class T>
  T read() {
    static_assert(std::is_trivially_copyable_v<T>, "ByteReader::read needs a trivially copyable type");
    constexpr byte_stream::Tag tag = byte_stream::tagFor<T>();
    expectTag(static_cast<std::uint8_t>(tag));
    if constexpr (tag == byte_stream::Tag::Raw) expectSize("raw value size", sizeof(T), getRaw<std::uint64_t>());
    return getRaw<T>();
  }

  std::string readString();

  template <class T>
  std::vector<T> readVector() {
    const std::uint64_t count = beginArray(byte_stream::tagFor<T>(), sizeof(T));
    std::vector<T> values(static_cast<std::size_t>(count));
    getBytes(values.data(), values.size() * sizeof(T));
    return values;
  }

  // Reads an array that must have exactly out.size() elements, into `out`.
  template <class T>
  void readInto(std::span<T> out) {
    const std::uint64_t count = beginArray(byte_stream::tagFor<T>(), sizeof(T));
    expectSize("array length", out.size(), count);
    getBytes(out.data(), out.size_bytes());
  }

  // Throws unless the next item is the header of section `name` in exactly `version`.
  void expectSection(std::string_view name, std::uint32_t version);

  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool atEnd() const { return pos_ == bytes_.size(); }

 private:
  void expectTag(std::uint8_t expected);
  // Checks the array tag and returns the element count, after checking that many
  // elements fit in what is left (a corrupt length must not allocate gigabytes).
  std::uint64_t beginArray(byte_stream::Tag element, std::size_t element_size);
  void expectSize(const char* what, std::uint64_t expected, std::uint64_t found) const;
  template <class T>
  T getRaw() {
    std::array<std::byte, sizeof(T)> raw;  // T need not be default-constructible
    getBytes(raw.data(), raw.size());
    return std::bit_cast<T>(raw);
  }
  void getBytes(void* out, std::size_t size);

  std::span<const std::byte> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace thermosed
