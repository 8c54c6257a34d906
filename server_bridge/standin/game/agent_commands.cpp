#include "server_bridge/standin/game/agent_commands.hpp"

#include "core/text/parse_number.hpp"
#include "server_bridge/codec/sexp_parser.hpp"

namespace ssl::standin {

using server_bridge::SexpView;

std::optional<AgentCommands> parse_agent_commands(std::string_view payload, std::string* error) {
  server_bridge::SexpDocument doc;
  server_bridge::SexpLimits limits;
  limits.max_depth = 8;  // agent messages nest two levels; deeper is garbage
  limits.max_nodes = 4096;
  if (auto err = doc.parse(payload, limits)) {
    if (error) *error = "byte " + std::to_string(err->offset) + ": " + err->message;
    return std::nullopt;
  }
  AgentCommands c;
  auto number = [](const SexpView& v) { return core::parse_double(v.atom()); };
  for (const SexpView e : doc.root()) {
    const std::string_view name = e.head();
    if (name == "syn") {
      ++c.syn;
    } else if (const auto joint = server_bridge::joint_from_effector(name)) {
      if (const auto v = number(e.child(1)); v && e.size() == 2) {
        c.joints.emplace_back(*joint, *v);
      } else {
        ++c.unknown;
      }
    } else if (name == "scene") {
      const std::string_view file = e.child(1).atom();
      const auto type = e.size() >= 3 ? core::parse_int(e.child(2).atom()) : std::optional<int>(0);
      if ((file == "rsg/agent/nao/nao_hetero.rsg" || file == "rsg/agent/nao/nao.rsg") && type) {
        c.scene_type = *type;
      } else {
        ++c.unknown;
      }
    } else if (name == "init") {
      const auto unum = core::parse_int(e.find("unum").child(1).atom());
      const std::string_view team = e.find("teamname").child(1).atom();
      if (unum && !team.empty()) {
        c.init = std::make_pair(*unum, std::string(team));
      } else {
        ++c.unknown;
      }
    } else if (name == "beam") {
      const auto x = number(e.child(1));
      const auto y = number(e.child(2));
      const auto r = number(e.child(3));
      if (x && y && r && e.size() == 4) {
        c.beam = std::array<double, 3>{*x, *y, *r};
      } else {
        ++c.unknown;
      }
    } else if (name == "say") {
      if (e.size() == 2 && e.child(1).is_atom()) {
        c.say = std::string(e.child(1).atom());
      } else {
        ++c.unknown;
      }
    } else if (name == "pass") {
      c.pass = true;
    } else {
      ++c.unknown;
    }
  }
  return c;
}

}  // namespace ssl::standin
