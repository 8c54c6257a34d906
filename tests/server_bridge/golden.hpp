#pragma once
// Golden messages captured from the real rcssserver3d 0.7.3, copied into tests/fixtures/.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ssl::server_bridge::testing {

inline std::string golden(const std::string& name) {
  const auto path = std::filesystem::path(SSL_TEST_FIXTURES) / "rcssserver3d-0.7.3/messages" / (name + ".sexp");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("missing fixture " + path.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace ssl::server_bridge::testing
