#include "learning/policy/binary_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <fstream>
#include <iterator>

namespace ssl::learning {

static_assert(std::endian::native == std::endian::little, "checkpoint and policy files are little-endian");

namespace {

constexpr char kMagic[8] = {'3', 'D', 'S', 'S', 'L', 'A', '3', 'C'};
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 8;
constexpr std::size_t kHashSize = 8;

std::string io_error(const std::filesystem::path& path, const char* call) {
  return path.string() + ": " + call + " failed: " + std::strerror(errno);
}

}  // namespace

std::uint64_t fnv1a(std::span<const char> bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

void ByteWriter::put_string(const std::string& s) {
  put<std::uint64_t>(s.size());
  out_.insert(out_.end(), s.begin(), s.end());
}

std::string ByteReader::get_string() {
  const auto n = get<std::uint64_t>();
  need(n);
  std::string s(data_.data() + pos_, n);
  pos_ += n;
  return s;
}

void ByteReader::fail(const std::string& what) const {
  throw FileFormatError(source_ + ": corrupt file at byte " + std::to_string(pos_) + ": " + what);
}

core::Expected<Envelope, EnvelopeFailure> read_envelope(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::Unexpected(EnvelopeFailure{EnvelopeError::kIo, name + ": cannot open"});
  Envelope e;
  e.data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) return core::Unexpected(EnvelopeFailure{EnvelopeError::kIo, name + ": read failed"});
  if (e.data.size() < 8 || std::memcmp(e.data.data(), kMagic, 8) != 0) {
    return core::Unexpected(
        EnvelopeFailure{EnvelopeError::kBadMagic, name + ": not a 3dSSL checkpoint or policy file (bad magic)"});
  }
  if (e.data.size() < kHeaderSize + kHashSize) {
    return core::Unexpected(EnvelopeFailure{EnvelopeError::kTruncated, name + ": truncated header (" +
                                                                         std::to_string(e.data.size()) + " bytes)"});
  }
  std::uint64_t size = 0;
  std::memcpy(&e.version, e.data.data() + 8, 4);
  std::memcpy(&e.kind, e.data.data() + 12, 4);
  std::memcpy(&size, e.data.data() + 16, 8);
  const std::size_t present = e.data.size() - kHeaderSize - kHashSize;
  if (size != present) {
    return core::Unexpected(EnvelopeFailure{EnvelopeError::kTruncated,
                                            name + ": payload of " + std::to_string(size) + " bytes declared, " +
                                                std::to_string(present) + " present (truncated file?)"});
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, e.data.data() + kHeaderSize + size, kHashSize);
  const std::span<const char> payload(e.data.data() + kHeaderSize, size);
  if (stored != fnv1a(payload)) {
    return core::Unexpected(EnvelopeFailure{EnvelopeError::kChecksum, name + ": checksum mismatch (corrupt file)"});
  }
  e.payload_begin = kHeaderSize;
  e.payload_end = kHeaderSize + size;
  return e;
}

core::Expected<core::Ok, std::string> write_envelope(const std::filesystem::path& path, FileKind kind,
                                                     std::span<const char> payload, std::uint32_t version) {
  ByteWriter file;
  std::vector<char> bytes(kMagic, kMagic + 8);
  file.put<std::uint32_t>(version);
  file.put<std::uint32_t>(static_cast<std::uint32_t>(kind));
  file.put<std::uint64_t>(payload.size());
  bytes.insert(bytes.end(), file.bytes().begin(), file.bytes().end());
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  const std::uint64_t hash = fnv1a(payload);
  const auto* h = reinterpret_cast<const char*>(&hash);
  bytes.insert(bytes.end(), h, h + kHashSize);

  auto tmp = path;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return core::Unexpected(io_error(tmp, "open"));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = io_error(tmp, "write");
      ::close(fd);
      return core::Unexpected(err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string err = io_error(tmp, "fsync");
    ::close(fd);
    return core::Unexpected(err);
  }
  if (::close(fd) != 0) return core::Unexpected(io_error(tmp, "close"));
  if (::rename(tmp.c_str(), path.c_str()) != 0) return core::Unexpected(io_error(path, "rename"));
  // The rename itself is durable only once the folder's entry is on disk.
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return core::Ok{};
}

}  // namespace ssl::learning
