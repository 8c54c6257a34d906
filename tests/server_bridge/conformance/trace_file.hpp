#pragma once
// Reads the real server's trace CSVs (tests/fixtures/rcssserver3d-0.7.3/traces/README.md).
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/text/parse_number.hpp"

namespace ssl::standin::testing {

class TraceFile {
 public:
  explicit TraceFile(const std::string& name) {
    const std::string path = std::string(SSL_TEST_FIXTURES) + "/rcssserver3d-0.7.3/traces/" + name;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("missing trace " + path);
    std::string line;
    std::getline(in, line);
    const auto header = split(line);
    for (std::size_t i = 0; i < header.size(); ++i) columns_[header[i]] = i;
    while (std::getline(in, line)) {
      if (!line.empty()) rows_.push_back(split(line));
    }
  }

  std::size_t size() const { return rows_.size(); }
  int cycle(std::size_t row) const { return static_cast<int>(*number(row, "cycle")); }
  bool has_column(const std::string& c) const { return columns_.count(c) > 0; }
  const std::string& text(std::size_t row, const std::string& column) const {
    return rows_.at(row).at(columns_.at(column));
  }
  std::optional<double> number(std::size_t row, const std::string& column) const {
    const auto it = columns_.find(column);
    if (it == columns_.end() || it->second >= rows_.at(row).size()) return std::nullopt;
    return core::parse_double(rows_[row][it->second]);
  }
  // The row whose cycle is `c`, or nullopt.
  std::optional<std::size_t> row_of_cycle(int c) const {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      if (cycle(i) == c) return i;
    }
    return std::nullopt;
  }

 private:
  static std::vector<std::string> split(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // the captures have CRLF line ends
    std::vector<std::string> out;
    std::string cell;
    std::istringstream s(line);
    while (std::getline(s, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
  }
  std::map<std::string, std::size_t> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace ssl::standin::testing
