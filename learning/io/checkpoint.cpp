#include "learning/io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace ssl::learning {

static_assert(std::endian::native == std::endian::little, "checkpoint files are little-endian");

namespace {

constexpr char kMagic[8] = {'3', 'D', 'S', 'S', 'L', 'A', '3', 'C'};
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 8;

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    out.insert(out.end(), p, p + sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    out.insert(out.end(), s.begin(), s.end());
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    if (v.empty()) return;  // data() may be null
    const auto* p = reinterpret_cast<const char*>(v.data());
    out.insert(out.end(), p, p + v.size() * sizeof(T));
  }
  std::vector<char> out;
};

class Reader {
 public:
  Reader(const std::vector<char>& data, std::size_t begin, std::size_t end, const std::string& path)
      : data_(data), pos_(begin), end_(end), path_(path) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(data_.data() + pos_, n);
    pos_ += n;
    return s;
  }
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
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(path_ + ": corrupt checkpoint at byte " + std::to_string(pos_) + ": " + what);
  }

 private:
  void need(std::uint64_t n) const {
    if (n > end_ - pos_) fail("truncated");
  }
  const std::vector<char>& data_;
  std::size_t pos_;
  std::size_t end_;
  const std::string& path_;
};

[[noreturn]] void fail_io(const std::filesystem::path& path, const char* call) {
  throw CheckpointError(path.string() + ": " + call + " failed: " + std::strerror(errno));
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  Writer payload;
  payload.put_string(c.experiment_xml);
  payload.put_string(c.observation_layout);
  payload.put<std::int64_t>(c.episodes);
  payload.put<std::int64_t>(c.env_steps);
  payload.put_vector(c.worker_episodes);
  payload.put_vector(c.recent_returns);
  payload.put_vector(c.optimizer.params);
  const bool training = c.kind == CheckpointKind::kTraining;
  payload.put_vector(training ? c.optimizer.m : std::vector<float>{});
  payload.put_vector(training ? c.optimizer.v : std::vector<float>{});
  payload.put<std::int64_t>(training ? c.optimizer.step : 0);

  Writer file;
  file.out.insert(file.out.end(), kMagic, kMagic + 8);
  file.put<std::uint32_t>(kCheckpointVersion);
  file.put<std::uint32_t>(static_cast<std::uint32_t>(c.kind));
  file.put<std::uint64_t>(payload.out.size());
  file.out.insert(file.out.end(), payload.out.begin(), payload.out.end());
  file.put<std::uint64_t>(fnv1a(payload.out.data(), payload.out.size()));

  auto tmp = path;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_io(tmp, "open");
  std::size_t done = 0;
  while (done < file.out.size()) {
    const ssize_t n = ::write(fd, file.out.data() + done, file.out.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail_io(tmp, "write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail_io(tmp, "fsync");
  }
  if (::close(fd) != 0) fail_io(tmp, "close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail_io(path, "rename");
  // The rename itself is durable only once the folder's entry is on disk.
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path.string() + ": cannot open checkpoint");
  const std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string name = path.string();
  if (data.size() < kHeaderSize + 8 || std::memcmp(data.data(), kMagic, 8) != 0) {
    throw CheckpointError(name + ": not a 3dSSL checkpoint (bad magic or too short)");
  }
  Reader header(data, 8, kHeaderSize, name);
  const auto version = header.get<std::uint32_t>();
  if (version != kCheckpointVersion) {
    throw CheckpointError(name + ": checkpoint format version " + std::to_string(version) + ", this build reads " +
                          std::to_string(kCheckpointVersion));
  }
  const auto kind = header.get<std::uint32_t>();
  if (kind != 1 && kind != 2) throw CheckpointError(name + ": unknown checkpoint kind " + std::to_string(kind));
  const auto size = header.get<std::uint64_t>();
  if (size != data.size() - kHeaderSize - 8) {
    throw CheckpointError(name + ": payload of " + std::to_string(size) + " bytes declared, " +
                          std::to_string(data.size() - kHeaderSize - 8) + " present (truncated file?)");
  }
  std::uint64_t stored;
  std::memcpy(&stored, data.data() + kHeaderSize + size, 8);
  if (stored != fnv1a(data.data() + kHeaderSize, size)) throw CheckpointError(name + ": checksum mismatch (corrupt file)");

  Reader r(data, kHeaderSize, kHeaderSize + size, name);
  Checkpoint c;
  c.kind = static_cast<CheckpointKind>(kind);
  c.experiment_xml = r.get_string();
  c.observation_layout = r.get_string();
  c.episodes = r.get<std::int64_t>();
  c.env_steps = r.get<std::int64_t>();
  c.worker_episodes = r.get_vector<std::int64_t>();
  c.recent_returns = r.get_vector<double>();
  c.optimizer.params = r.get_vector<float>();
  c.optimizer.m = r.get_vector<float>();
  c.optimizer.v = r.get_vector<float>();
  c.optimizer.step = r.get<std::int64_t>();
  if (!r.at_end()) r.fail("trailing bytes");
  if (c.kind == CheckpointKind::kTraining &&
      (c.optimizer.m.size() != c.optimizer.params.size() || c.optimizer.v.size() != c.optimizer.params.size())) {
    r.fail("optimizer moments do not match the parameters");
  }
  return c;
}

}  // namespace ssl::learning
