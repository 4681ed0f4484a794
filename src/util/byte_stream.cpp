#include "util/byte_stream.hpp"

#include <cstring>
#include <stdexcept>

namespace thermosed {

namespace byte_stream {

namespace {

// Written as a native uint32: a reader of the other byte order sees 0x04030201.
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
constexpr auto kArrayFlag = static_cast<std::uint8_t>(Tag::ArrayOf);

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error("byte stream: " + message); }

}  // namespace

std::string tagName(std::uint8_t tag) {
  if (tag & kArrayFlag) return "array of " + tagName(static_cast<std::uint8_t>(tag & ~kArrayFlag));
  switch (static_cast<Tag>(tag)) {
    case Tag::Bool: return "bool";
    case Tag::Int8: return "int8";
    case Tag::UInt8: return "uint8";
    case Tag::Int16: return "int16";
    case Tag::UInt16: return "uint16";
    case Tag::Int32: return "int32";
    case Tag::UInt32: return "uint32";
    case Tag::Int64: return "int64";
    case Tag::UInt64: return "uint64";
    case Tag::Float: return "float";
    case Tag::Double: return "double";
    case Tag::Raw: return "raw value";
    case Tag::String: return "string";
    case Tag::Section: return "section header";
    case Tag::ArrayOf: break;
  }
  return "unknown tag " + std::to_string(tag);
}

}  // namespace byte_stream

using byte_stream::Tag;
using byte_stream::fail;

void ByteWriter::putBytes(const void* data, std::size_t size) {
  if (size == 0) return;
  const auto* first = static_cast<const std::byte*>(data);
  bytes_.insert(bytes_.end(), first, first + size);
}

void ByteWriter::writeString(std::string_view text) {
  putTag(static_cast<std::uint8_t>(Tag::String));
  putRaw(static_cast<std::uint64_t>(text.size()));
  putBytes(text.data(), text.size());
}

void ByteWriter::beginSection(std::string_view name, std::uint32_t version) {
  putTag(static_cast<std::uint8_t>(Tag::Section));
  putRaw(byte_stream::kByteOrderMark);
  putRaw(static_cast<std::uint64_t>(name.size()));
  putBytes(name.data(), name.size());
  putRaw(version);
}

void ByteReader::getBytes(void* out, std::size_t size) {
  if (size > remaining()) {
    fail("needs " + std::to_string(size) + " more bytes at byte " + std::to_string(pos_) +
         " but the stream ends at byte " + std::to_string(bytes_.size()) + " (truncated?)");
  }
  if (size == 0) return;
  std::memcpy(out, bytes_.data() + pos_, size);
  pos_ += size;
}

void ByteReader::expectTag(std::uint8_t expected) {
  const std::size_t at = pos_;
  const auto found = getRaw<std::uint8_t>();
  if (found != expected) {
    fail("expected " + byte_stream::tagName(expected) + " at byte " + std::to_string(at) + ", found " +
         byte_stream::tagName(found));
  }
}

void ByteReader::expectSize(const char* what, std::uint64_t expected, std::uint64_t found) const {
  if (found != expected) {
    fail(std::string(what) + " before byte " + std::to_string(pos_) + ": expected " + std::to_string(expected) +
         ", found " + std::to_string(found));
  }
}

std::uint64_t ByteReader::beginArray(Tag element, std::size_t element_size) {
  expectTag(static_cast<std::uint8_t>(element) | static_cast<std::uint8_t>(Tag::ArrayOf));
  const auto count = getRaw<std::uint64_t>();
  if (count > remaining() / element_size) {
    fail("array of " + std::to_string(count) + " elements at byte " + std::to_string(pos_) + " needs " +
         std::to_string(count * element_size) + " bytes, only " + std::to_string(remaining()) +
         " are left (truncated?)");
  }
  return count;
}

std::string ByteReader::readString() {
  expectTag(static_cast<std::uint8_t>(Tag::String));
  const auto length = getRaw<std::uint64_t>();
  if (length > remaining()) {
    fail("string of " + std::to_string(length) + " bytes at byte " + std::to_string(pos_) + ", only " +
         std::to_string(remaining()) + " are left (truncated?)");
  }
  std::string text(static_cast<std::size_t>(length), '\0');
  getBytes(text.data(), text.size());
  return text;
}

void ByteReader::expectSection(std::string_view name, std::uint32_t version) {
  const std::string wanted = "section '" + std::string(name) + "' version " + std::to_string(version);
  const std::size_t at = pos_;
  const auto tag = getRaw<std::uint8_t>();
  if (tag != static_cast<std::uint8_t>(Tag::Section)) {
    fail("expected " + wanted + " at byte " + std::to_string(at) + ", found " + byte_stream::tagName(tag));
  }
  if (getRaw<std::uint32_t>() != byte_stream::kByteOrderMark) {
    fail("expected " + wanted + " at byte " + std::to_string(at) +
         ", found a header of another byte order (streams are native-endian)");
  }
  const auto length = getRaw<std::uint64_t>();
  if (length > remaining()) fail("section name at byte " + std::to_string(pos_) + " runs past the end (truncated?)");
  std::string found_name(static_cast<std::size_t>(length), '\0');
  getBytes(found_name.data(), found_name.size());
  const auto found_version = getRaw<std::uint32_t>();
  if (found_name != name || found_version != version) {
    fail("expected " + wanted + " at byte " + std::to_string(at) + ", found section '" + found_name + "' version " +
         std::to_string(found_version));
  }
}

}  // namespace thermosed
