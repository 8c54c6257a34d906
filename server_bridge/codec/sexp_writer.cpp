#include "server_bridge/codec/sexp_writer.hpp"

#include <charconv>
#include <cmath>

namespace ssl::server_bridge {
namespace {

// Appends `value` in fixed notation; returns the number of characters written.
std::size_t append_fixed(std::string& out, double value, int decimals) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (ec != std::errc{}) {
    out.append("0");  // only for magnitudes beyond 1e60, which no protocol value has
    return 1;
  }
  out.append(buffer, end);
  return static_cast<std::size_t>(end - buffer);
}

void append_trimmed(std::string& out, double value, int max_decimals) {
  if (!std::isfinite(value)) value = 0.0;  // callers validate; never emit "nan" on the wire
  const std::size_t start = out.size();
  append_fixed(out, value, max_decimals);
  if (max_decimals > 0) {
    while (out.size() > start && out.back() == '0' && out[out.size() - 2] != '.') out.pop_back();
  } else {
    out.append(".0");
  }
  const std::string_view written(out.data() + start, out.size() - start);
  if (written == "-0.0") out.replace(start, 4, "0.0");
}

}  // namespace

void SexpWriter::separate() {
  if (!out_.empty() && out_.back() != '(') out_.push_back(' ');
}

SexpWriter& SexpWriter::open(std::string_view head) {
  // "(init (unum 1)(teamname A))": a space after an atom, none between lists.
  if (!out_.empty() && out_.back() != '(' && out_.back() != ')') out_.push_back(' ');
  out_.push_back('(');
  out_.append(head);
  return *this;
}

SexpWriter& SexpWriter::close() {
  out_.push_back(')');
  return *this;
}

SexpWriter& SexpWriter::atom(std::string_view text) {
  separate();
  out_.append(text);
  return *this;
}

SexpWriter& SexpWriter::integer(std::int64_t value) {
  separate();
  char buffer[24];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)ec;
  out_.append(buffer, end);
  return *this;
}

SexpWriter& SexpWriter::number(double value, int max_decimals) {
  separate();
  append_trimmed(out_, value, max_decimals);
  return *this;
}

SexpWriter& SexpWriter::fixed(double value, int decimals) {
  separate();
  if (!std::isfinite(value)) value = 0.0;
  append_fixed(out_, value, decimals);
  return *this;
}

std::string format_number(double value, int max_decimals) {
  std::string out;
  append_trimmed(out, value, max_decimals);
  return out;
}

}  // namespace ssl::server_bridge
