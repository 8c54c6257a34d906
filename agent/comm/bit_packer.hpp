#pragma once
// Bits to say text and back. A say message holds at most 20 characters of 0x21..0x7E without
// '(' and ')' (protocol.md 7); we use 64 of them (digits, letters, '*', '_'), which any
// S-expression reader keeps as a plain atom, so every character carries 6 bits: 120 bits.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ssl::agent {

inline constexpr int kSayMaxChars = 20;
inline constexpr int kBitsPerChar = 6;
inline constexpr int kSayMaxBits = kSayMaxChars * kBitsPerChar;

class BitWriter {
 public:
  // Appends the low `bits` bits of `value`, most significant first.
  void write(std::uint64_t value, int bits);
  int size_bits() const { return bits_; }
  // The text, padded with zero bits to whole characters.
  std::string text() const;

 private:
  std::string chars_;
  int bits_ = 0;
  std::uint32_t pending_ = 0;
  int pending_bits_ = 0;
};

class BitReader {
 public:
  // Fails (nullopt) on a character outside the alphabet.
  static std::optional<BitReader> from_text(std::string_view text);
  // Reads `bits` bits; nullopt when the text is too short.
  std::optional<std::uint64_t> read(int bits);

 private:
  std::string values_;  // one 6-bit value per character
  int position_ = 0;    // in bits
};

// Quantisation of a bounded value onto `bits` bits (round to nearest level, clamped).
std::uint64_t quantise(double value, double lo, double hi, int bits);
double dequantise(std::uint64_t code, double lo, double hi, int bits);

}  // namespace ssl::agent
