#pragma once
// Golden agent messages from the real server, decoded.
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "server_bridge/percept/percept_decoder.hpp"

namespace ssl::agent::testing {

inline std::string golden_text(const std::string& name) {
  const std::string path = std::string(SSL_TEST_FIXTURES) + "/rcssserver3d-0.7.3/messages/" + name + ".sexp";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline server_bridge::Percept golden_percept(const std::string& name) {
  server_bridge::PerceptDecoder decoder;
  server_bridge::Percept p;
  if (auto err = decoder.decode(golden_text(name), p)) throw std::runtime_error(name + ": " + err->message);
  return p;
}

}  // namespace ssl::agent::testing
