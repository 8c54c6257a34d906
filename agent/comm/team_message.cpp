#include "agent/comm/team_message.hpp"

#include <cmath>
#include <numbers>

#include "agent/comm/bit_packer.hpp"

namespace ssl::agent {

namespace {

constexpr int kVersion = 1;
constexpr int kVersionBits = 2;
constexpr int kUnumBits = 4;
constexpr int kTimeBits = 8;
constexpr double kTimeTick_s = 0.04;
constexpr int kXBits = 10;
constexpr int kYBits = 10;
constexpr int kHeadingBits = 6;
// Positions a bit beyond the field so that players and balls just outside still fit.
constexpr double kMaxX = 16.0;
constexpr double kMaxY = 11.0;
constexpr int kFixedBits = kVersionBits + kUnumBits + kTimeBits + 2 * (kXBits + kYBits) + kHeadingBits + 2;
constexpr int kPayloadChars = kSayMaxChars - 1;  // the last character is the check

char check_char(std::string_view payload) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < payload.size(); ++i) sum += static_cast<unsigned char>(payload[i]) * static_cast<std::uint32_t>(i + 1);
  BitWriter w;
  w.write(sum % 64, kBitsPerChar);
  return w.text()[0];
}

bool fits(const CommLayout& layout) {
  return layout.values >= 0 && layout.bits_per_value >= 1 && layout.bits_per_value <= 16 &&
         kFixedBits + layout.bits() <= kPayloadChars * kBitsPerChar;
}

}  // namespace

int max_comm_bits() { return kPayloadChars * kBitsPerChar - kFixedBits; }

std::optional<std::string> encode_team_message(const TeamMessage& m, const CommLayout& layout) {
  if (!fits(layout) || m.unum < 1 || m.unum > 11) return std::nullopt;
  BitWriter w;
  w.write(kVersion, kVersionBits);
  w.write(static_cast<std::uint64_t>(m.unum), kUnumBits);
  const auto ticks = static_cast<std::int64_t>(std::llround(m.time_s / kTimeTick_s));
  w.write(static_cast<std::uint64_t>(ticks) & ((1U << kTimeBits) - 1), kTimeBits);
  w.write(quantise(m.pose.position.x(), -kMaxX, kMaxX, kXBits), kXBits);
  w.write(quantise(m.pose.position.y(), -kMaxY, kMaxY, kYBits), kYBits);
  // Heading on a circle: 64 sectors, 0 = facing +x.
  const double turns = wrap_angle(m.pose.heading_rad) / (2 * std::numbers::pi);
  w.write(static_cast<std::uint64_t>(std::llround(turns * 64)) & 63U, kHeadingBits);
  w.write(m.fallen ? 1 : 0, 1);
  w.write(m.ball ? 1 : 0, 1);
  const Eigen::Vector2d ball = m.ball.value_or(Eigen::Vector2d::Zero());
  w.write(quantise(ball.x(), -kMaxX, kMaxX, kXBits), kXBits);
  w.write(quantise(ball.y(), -kMaxY, kMaxY, kYBits), kYBits);
  for (int i = 0; i < layout.values; ++i) {
    const double v = i < static_cast<int>(m.comm.size()) ? m.comm[static_cast<std::size_t>(i)] : 0.0;
    w.write(quantise(v, -1, 1, layout.bits_per_value), layout.bits_per_value);
  }
  std::string text = w.text();
  text.push_back(check_char(text));
  return text;
}

std::optional<TeamMessage> decode_team_message(std::string_view text, const CommLayout& layout, double heard_at_s) {
  if (!fits(layout) || text.size() < 2 || text.size() > static_cast<std::size_t>(kSayMaxChars)) return std::nullopt;
  const int payload_bits = kFixedBits + layout.bits();
  const std::size_t payload_chars = static_cast<std::size_t>((payload_bits + kBitsPerChar - 1) / kBitsPerChar);
  if (text.size() != payload_chars + 1) return std::nullopt;
  const std::string_view payload = text.substr(0, payload_chars);
  if (check_char(payload) != text.back()) return std::nullopt;
  auto r = BitReader::from_text(payload);
  if (!r) return std::nullopt;
  auto get = [&](int bits) { return *r->read(bits); };  // lengths were checked above
  if (get(kVersionBits) != kVersion) return std::nullopt;
  TeamMessage m;
  m.unum = static_cast<int>(get(kUnumBits));
  if (m.unum < 1 || m.unum > 11) return std::nullopt;
  const auto stamp = static_cast<std::int64_t>(get(kTimeBits));
  const auto heard_ticks = static_cast<std::int64_t>(std::llround(heard_at_s / kTimeTick_s));
  const std::int64_t modulus = std::int64_t{1} << kTimeBits;
  const std::int64_t age = ((heard_ticks - stamp) % modulus + modulus) % modulus;
  m.time_s = static_cast<double>(heard_ticks - age) * kTimeTick_s;
  const double x = dequantise(get(kXBits), -kMaxX, kMaxX, kXBits);
  const double y = dequantise(get(kYBits), -kMaxY, kMaxY, kYBits);
  const double heading = wrap_angle(static_cast<double>(get(kHeadingBits)) / 64 * 2 * std::numbers::pi);
  m.pose = {{x, y}, heading};
  m.fallen = get(1) == 1;
  const bool has_ball = get(1) == 1;
  const double bx = dequantise(get(kXBits), -kMaxX, kMaxX, kXBits);
  const double by = dequantise(get(kYBits), -kMaxY, kMaxY, kYBits);
  if (has_ball) m.ball = Eigen::Vector2d(bx, by);
  for (int i = 0; i < layout.values; ++i) {
    m.comm.push_back(static_cast<float>(dequantise(get(layout.bits_per_value), -1, 1, layout.bits_per_value)));
  }
  return m;
}

}  // namespace ssl::agent
