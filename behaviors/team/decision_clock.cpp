#include "behaviors/team/decision_clock.hpp"

#include <charconv>

namespace ssl::behaviors {

namespace {

std::optional<int> parse_int(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

}  // namespace

std::optional<std::string> DecisionClock::invalid() const {
  if (min_cycles < 1) return "the shortest decision is " + std::to_string(min_cycles) + " cycles (at least 1)";
  if (max_cycles < min_cycles) {
    return "the longest decision (" + std::to_string(max_cycles) + " cycles) is shorter than the shortest (" +
           std::to_string(min_cycles) + ")";
  }
  return std::nullopt;
}

core::Expected<DecisionClock, std::string> parse_decision_cycles(std::string_view text) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) {
    return core::Unexpected("'" + std::string(text) + "': expected MIN:MAX, in cycles (e.g. 10:100)");
  }
  const auto min = parse_int(text.substr(0, colon));
  const auto max = parse_int(text.substr(colon + 1));
  if (!min || !max) return core::Unexpected("'" + std::string(text) + "': MIN and MAX must be whole numbers of cycles");
  const DecisionClock clock{*min, *max};
  if (auto why = clock.invalid()) return core::Unexpected("'" + std::string(text) + "': " + *why);
  return clock;
}

}  // namespace ssl::behaviors
