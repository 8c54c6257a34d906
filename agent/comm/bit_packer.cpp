#include "agent/comm/bit_packer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ssl::agent {

namespace {

constexpr std::string_view kAlphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz*_";
static_assert(kAlphabet.size() == 64);

constexpr std::array<std::int8_t, 128> make_index() {
  std::array<std::int8_t, 128> idx{};
  for (auto& v : idx) v = -1;
  for (std::size_t i = 0; i < kAlphabet.size(); ++i) idx[static_cast<std::size_t>(kAlphabet[i])] = static_cast<std::int8_t>(i);
  return idx;
}
constexpr auto kIndex = make_index();

}  // namespace

void BitWriter::write(std::uint64_t value, int bits) {
  for (int i = bits - 1; i >= 0; --i) {
    pending_ = (pending_ << 1) | static_cast<std::uint32_t>((value >> i) & 1U);
    ++bits_;
    if (++pending_bits_ == kBitsPerChar) {
      chars_.push_back(kAlphabet[pending_]);
      pending_ = 0;
      pending_bits_ = 0;
    }
  }
}

std::string BitWriter::text() const {
  std::string t = chars_;
  if (pending_bits_ > 0) t.push_back(kAlphabet[pending_ << (kBitsPerChar - pending_bits_)]);
  return t;
}

std::optional<BitReader> BitReader::from_text(std::string_view text) {
  BitReader r;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= kIndex.size() || kIndex[u] < 0) return std::nullopt;
    r.values_.push_back(static_cast<char>(kIndex[u]));
  }
  return r;
}

std::optional<std::uint64_t> BitReader::read(int bits) {
  if (position_ + bits > static_cast<int>(values_.size()) * kBitsPerChar) return std::nullopt;
  std::uint64_t v = 0;
  for (int i = 0; i < bits; ++i, ++position_) {
    const auto c = static_cast<unsigned>(values_[static_cast<std::size_t>(position_ / kBitsPerChar)]);
    const int shift = kBitsPerChar - 1 - position_ % kBitsPerChar;
    v = (v << 1) | ((c >> shift) & 1U);
  }
  return v;
}

std::uint64_t quantise(double value, double lo, double hi, int bits) {
  const double levels = static_cast<double>((std::uint64_t{1} << bits) - 1);
  const double t = std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
  return static_cast<std::uint64_t>(std::lround(t * levels));
}

double dequantise(std::uint64_t code, double lo, double hi, int bits) {
  const double levels = static_cast<double>((std::uint64_t{1} << bits) - 1);
  return lo + (hi - lo) * static_cast<double>(code) / levels;
}

}  // namespace ssl::agent
