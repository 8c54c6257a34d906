#include "core/text/parse_number.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace ssl::core {
namespace {

template <class T>
std::optional<T> parse_with_from_chars(std::string_view text) {
  if (text.empty()) return std::nullopt;
  // from_chars rejects a leading '+', which both XSD numbers and hand-written files use.
  if (text.front() == '+') {
    text.remove_prefix(1);
    if (text.empty() || text.front() == '-' || text.front() == '+') return std::nullopt;
  }
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end) return std::nullopt;
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) return std::nullopt;
  }
  return value;
}

// Fast path for the plain decimals that dominate protocol traffic ("-12.34", "0.00"): with at
// most 15 significant digits the mantissa and the power of ten are exact doubles, so one IEEE
// division gives the correctly rounded value, bit for bit what from_chars returns.
std::optional<double> parse_plain_decimal(std::string_view text) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  std::size_t i = 0;
  const bool negative = !text.empty() && text[0] == '-';
  if (negative || (!text.empty() && text[0] == '+')) i = 1;
  std::uint64_t mantissa = 0;
  int digits = 0;
  int decimals = 0;
  bool seen_point = false;
  bool any_digit = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      any_digit = true;
      if (mantissa != 0 || c != '0') ++digits;
      if (digits > 15) return std::nullopt;
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      decimals += seen_point;
    } else if (c == '.' && !seen_point) {
      seen_point = true;
    } else {
      return std::nullopt;  // exponent or junk: leave it to from_chars
    }
  }
  if (!any_digit || decimals > 15) return std::nullopt;
  const double value = static_cast<double>(mantissa) / kPow10[decimals];
  return negative ? -value : value;
}

}  // namespace

std::optional<double> parse_double(std::string_view text) {
  if (text.size() <= 17) {
    if (auto fast = parse_plain_decimal(text)) return fast;
  }
  return parse_with_from_chars<double>(text);
}
std::optional<float> parse_float(std::string_view text) { return parse_with_from_chars<float>(text); }
std::optional<std::int64_t> parse_int64(std::string_view text) {
  return parse_with_from_chars<std::int64_t>(text);
}
std::optional<int> parse_int(std::string_view text) { return parse_with_from_chars<int>(text); }

std::optional<bool> parse_bool(std::string_view text) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  return std::nullopt;
}

std::string_view trim(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\n";
  const auto first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(kSpace);
  return text.substr(first, last - first + 1);
}

}  // namespace ssl::core
