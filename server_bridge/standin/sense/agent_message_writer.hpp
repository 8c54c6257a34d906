#pragma once
// SenseFrame -> the payload the real rcssserver3d 0.7.3 sends to one agent in one cycle, byte
// for byte: perceptor order, spacing, "%.2f" floats (protocol.md 2, 5, 13.6).
#include <string>

#include "server_bridge/standin/sense/sense_frame.hpp"

namespace ssl::standin {

// Replaces the contents of `out` (its capacity is kept, so a loop reuses one string).
void write_agent_message(const SenseFrame& frame, std::string& out);

}  // namespace ssl::standin
