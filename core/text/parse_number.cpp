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

}  // namespace

std::optional<double> parse_double(std::string_view text) { return parse_with_from_chars<double>(text); }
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
