#pragma once
// Locale-independent number parsing shared by the configuration loader and the protocol codec:
// the text formats we read (XML attributes, S-expressions) always use '.' as the decimal point,
// whatever LC_NUMERIC a host or a linked library has set.
#include <cstdint>
#include <optional>
#include <string_view>

namespace ssl::core {

// The whole of `text` must be the number (no surrounding spaces, no trailing junk).
// Non-finite values (nan, inf) are rejected: no file or message we read means them.
std::optional<double> parse_double(std::string_view text);
std::optional<float> parse_float(std::string_view text);
std::optional<std::int64_t> parse_int64(std::string_view text);
std::optional<int> parse_int(std::string_view text);
// "true"/"false"/"1"/"0", as XSD's xs:boolean spells them.
std::optional<bool> parse_bool(std::string_view text);

// Strips the XML whitespace characters (space, tab, CR, LF) from both ends.
std::string_view trim(std::string_view text);

}  // namespace ssl::core
