#pragma once
// Reads a trace CSV of tests/fixtures/rcssserver3d-0.7.3/traces by column name.
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssl::agent::testing {

class TraceCsv {
 public:
  explicit TraceCsv(const std::string& name) {
    const std::string path = std::string(SSL_TEST_FIXTURES) + "/rcssserver3d-0.7.3/traces/" + name;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string line;
    std::getline(in, line);
    const auto header = split(line);
    for (std::size_t i = 0; i < header.size(); ++i) column_[header[i]] = i;
    while (std::getline(in, line)) rows_.push_back(split(line));
  }

  std::size_t rows() const { return rows_.size(); }
  // Empty cells (a perceptor not sent that cycle) are nullopt.
  std::optional<double> get(std::size_t row, const std::string& column) const {
    const auto it = column_.find(column);
    if (it == column_.end()) throw std::runtime_error("no column " + column);
    const auto& r = rows_[row];
    if (it->second >= r.size() || r[it->second].empty()) return std::nullopt;
    return std::stod(r[it->second]);
  }
  std::string text(std::size_t row, const std::string& column) const { return rows_[row][column_.at(column)]; }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
  }

  std::map<std::string, std::size_t> column_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace ssl::agent::testing
