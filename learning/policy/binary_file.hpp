#pragma once
// The envelope shared by checkpoints and policy files (DESIGN.md, "Files users touch"): one
// versioned, checksummed binary file, written atomically (temporary file, fsync, rename, fsync
// of the folder), so that a crash never leaves a half-written file where the last good one was.
//
// Layout (little-endian): "3DSSLA3C" magic, u32 format version, u32 kind, u64 payload size,
// payload, u64 FNV-1a hash of the payload. The payload is a sequence of fixed-size values,
// length-prefixed strings and length-prefixed vectors.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/expected.hpp"

namespace ssl::learning {

// 2: the communicator starts on a 64-byte boundary of the parameter vector (a3c3_model.hpp).
// 3: policy files hold their networks' layout and the deployment metadata (policy_file.hpp);
//    training checkpoints are unchanged.
inline constexpr std::uint32_t kFileFormatVersion = 3;
inline constexpr std::uint32_t kOldestFileFormatVersion = 2;

enum class FileKind : std::uint32_t { kTraining = 1, kPolicy = 2 };

std::uint64_t fnv1a(std::span<const char> bytes);

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    out_.insert(out_.end(), p, p + sizeof(T));
  }
  void put_string(const std::string& s);
  template <class T, class A>
  void put_vector(const std::vector<T, A>& v) {
    put<std::uint64_t>(v.size());
    if (v.empty()) return;  // data() may be null
    const auto* p = reinterpret_cast<const char*>(v.data());
    out_.insert(out_.end(), p, p + v.size() * sizeof(T));
  }
  const std::vector<char>& bytes() const { return out_; }

 private:
  std::vector<char> out_;
};

// A payload that does not parse: the message names the source and the byte offset.
class FileFormatError : public std::runtime_error {
 public:
  explicit FileFormatError(const std::string& message) : std::runtime_error(message) {}
};

// Reads the payload of an envelope; every read is bounds-checked against the payload's end, so
// a length field cannot make it read or allocate beyond the file.
class ByteReader {
 public:
  ByteReader(std::span<const char> file, std::size_t begin, std::size_t end, std::string source)
      : data_(file), pos_(begin), end_(end), source_(std::move(source)) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string get_string();
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > (end_ - pos_) / sizeof(T)) fail("a vector of " + std::to_string(n) + " entries overruns the file");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  bool at_end() const { return pos_ == end_; }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void need(std::uint64_t n) const {
    if (n > end_ - pos_) fail("truncated");
  }
  std::span<const char> data_;
  std::size_t pos_;
  std::size_t end_;
  std::string source_;
};

enum class EnvelopeError { kIo, kBadMagic, kTruncated, kChecksum };

struct EnvelopeFailure {
  EnvelopeError kind = EnvelopeError::kIo;
  std::string message;  // starts with the path
};

// A whole file whose magic, declared size and checksum have been checked; the version and the
// kind are for the caller to judge.
struct Envelope {
  std::vector<char> data;
  std::uint32_t version = 0;
  std::uint32_t kind = 0;
  std::size_t payload_begin = 0;
  std::size_t payload_end = 0;
  ByteReader payload_reader(const std::string& source) const {
    return ByteReader(data, payload_begin, payload_end, source);
  }
};

core::Expected<Envelope, EnvelopeFailure> read_envelope(const std::filesystem::path& path);

// Writes the envelope of `payload` atomically; the error names the path and the failing call.
// `version` is for tests that make files of an older format.
core::Expected<core::Ok, std::string> write_envelope(const std::filesystem::path& path, FileKind kind,
                                                     std::span<const char> payload,
                                                     std::uint32_t version = kFileFormatVersion);

}  // namespace ssl::learning
