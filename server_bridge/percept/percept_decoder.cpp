#include "server_bridge/percept/percept_decoder.hpp"

#include <numbers>

#include "core/text/parse_number.hpp"

namespace ssl::server_bridge {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Thrown inside the decoder only; decode() turns it into a DecodeError.
struct Failure {
  std::size_t offset;
  std::string message;
};

[[noreturn]] void fail(const SexpView& at, std::string message) { throw Failure{at.offset(), std::move(message)}; }

double number(const SexpView& v, std::string_view what) {
  if (!v.is_atom()) fail(v, std::string("expected a number for ") + std::string(what));
  const auto d = core::parse_double(v.atom());
  if (!d) fail(v, "'" + std::string(v.atom()) + "' is not a finite number (" + std::string(what) + ")");
  return *d;
}

int integer(const SexpView& v, std::string_view what) {
  if (!v.is_atom()) fail(v, std::string("expected an integer for ") + std::string(what));
  const auto i = core::parse_int(v.atom());
  if (!i) fail(v, "'" + std::string(v.atom()) + "' is not an integer (" + std::string(what) + ")");
  return *i;
}

std::string_view word(const SexpView& v, std::string_view what) {
  if (!v.is_atom()) fail(v, std::string("expected a name for ") + std::string(what));
  return v.atom();
}

// (name x y z) -> the three numbers.
Eigen::Vector3d vec3(const SexpView& list, std::string_view what) {
  if (list.size() != 4) fail(list, "expected 3 numbers in (" + std::string(what) + " ...)");
  const SexpView x = list.child(1);
  const SexpView y = x.next();
  return {number(x, what), number(y, what), number(y.next(), what)};
}

// The field (name ...) of a perceptor, which must be there.
SexpView required(const SexpView& list, std::string_view name) {
  const SexpView f = list.find(name);
  if (!f.valid()) fail(list, "(" + std::string(list.head()) + " ...) has no (" + std::string(name) + " ...)");
  return f;
}

// (pol distance horizontal_deg vertical_deg)
Polar polar(const SexpView& list) {
  if (!list.is_list() || list.head() != "pol" || list.size() != 4) fail(list, "expected (pol distance h v)");
  const SexpView d = list.child(1);
  const SexpView h = d.next();
  return {number(d, "pol"), number(h, "pol") * kDegToRad, number(h.next(), "pol") * kDegToRad};
}

template <class T>
void set_once(std::optional<T>& slot, T value, const SexpView& at, std::string_view what) {
  if (slot) fail(at, "duplicate " + std::string(what));
  slot = std::move(value);
}

// The same, for perceptors keyed by name; the message is only built when it is needed.
template <class T>
void set_once_named(std::optional<T>& slot, T value, const SexpView& at, std::string_view perceptor,
                    std::string_view name) {
  if (slot) fail(at, "duplicate (" + std::string(perceptor) + " (n " + std::string(name) + ") ...)");
  slot = std::move(value);
}

template <std::size_t N>
std::optional<std::size_t> index_in(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return i;
  }
  return std::nullopt;
}

class Decoder {
 public:
  explicit Decoder(Percept& out) : out_(out) {}

  void perceptor(const SexpView& p) {
    if (!p.is_list()) fail(p, "expected a perceptor list");
    const std::string_view name = p.head();
    if (name == "HJ") return hinge(p);
    if (name == "time") return set_once(out_.time_s, number(required(p, "now").child(1), "time"), p, "(time ...)");
    if (name == "GS") return game_state(p);
    if (name == "GYR") {
      return set_once(out_.gyro_rad_s, Eigen::Vector3d(vec3(required(p, "rt"), "rt") * kDegToRad), p, "(GYR ...)");
    }
    if (name == "ACC") return set_once(out_.accel_m_s2, vec3(required(p, "a"), "a"), p, "(ACC ...)");
    if (name == "FRP") return force(p);
    if (name == "See") return see(p);
    if (name == "hear") return hear(p);
    if (name.empty()) fail(p, "perceptor without a name");
    ++out_.unknown_perceptors;
  }

 private:
  void hinge(const SexpView& p) {
    const std::string_view joint = word(required(p, "n").child(1), "HJ name");
    const double angle_deg = number(required(p, "ax").child(1), "HJ angle");
    const auto id = joint_from_perceptor(joint);
    if (!id) {
      ++out_.unknown_fields;
      return;
    }
    set_once_named(out_.joint_angle_rad[index_of(*id)], angle_deg * kDegToRad, p, "HJ", joint);
  }

  void game_state(const SexpView& p) {
    if (out_.game_state) fail(p, "duplicate (GS ...)");
    GameStatePercept gs;
    bool have_mode = false;
    for (auto it = p.first().next(); it.valid(); it = it.next()) {
      const std::string_view field = it.head();
      const SexpView value = it.child(1);
      if (!it.is_list() || it.size() != 2) fail(it, "expected (field value) in (GS ...)");
      if (field == "unum") {
        gs.unum = integer(value, "unum");
      } else if (field == "team") {
        const std::string_view t = word(value, "team");
        if (t != "left" && t != "right") fail(value, "team must be left or right, got '" + std::string(t) + "'");
        gs.side = t == "left" ? Side::kLeft : Side::kRight;
      } else if (field == "sl") {
        gs.score_left = integer(value, "sl");
      } else if (field == "sr") {
        gs.score_right = integer(value, "sr");
      } else if (field == "t") {
        gs.game_time_s = number(value, "t");
      } else if (field == "pm") {
        gs.play_mode = play_mode_from_name(word(value, "pm"));
        have_mode = true;
      } else {
        ++out_.unknown_fields;
      }
    }
    if (!have_mode) fail(p, "(GS ...) has no (pm ...)");
    out_.game_state = gs;
  }

  void force(const SexpView& p) {
    const SexpView n = required(p, "n").child(1);
    const auto foot = index_in(kFootNames, word(n, "FRP name"));
    if (!foot) {
      ++out_.unknown_fields;
      return;
    }
    ForceResistance f{vec3(required(p, "c"), "c"), vec3(required(p, "f"), "f")};
    set_once_named(out_.force[*foot], f, p, "FRP", n.atom());
  }

  // (hear TEAM TIME self|DIRECTION MESSAGE); servers without message labels omit TEAM.
  void hear(const SexpView& p) {
    HeardMessage m;
    SexpView it = p.child(1);
    if (p.size() == 5) {
      m.team = word(it, "hear team");
      it = it.next();
    } else if (p.size() != 4) {
      fail(p, "expected (hear [team] time self|direction message)");
    }
    m.game_time_s = number(it, "hear time");
    it = it.next();
    if (word(it, "hear direction") == "self") {
      m.self = true;
    } else {
      m.direction_rad = number(it, "hear direction") * kDegToRad;
    }
    m.text = word(it.next(), "hear message");
    out_.heard.push_back(std::move(m));
  }

  void see(const SexpView& p) {
    if (out_.vision) fail(p, "duplicate (See ...)");
    VisionPercept& v = out_.vision.emplace();  // reuses the vectors of the previous See
    for (auto it = p.first().next(); it.valid(); it = it.next()) {
      if (!it.is_list()) fail(it, "expected an object list in (See ...)");
      const std::string_view name = it.head();
      if (name == "B") {
        set_once(v.ball, polar(it.child(1)), it, "ball");
      } else if (name == "P") {
        player(it, v.players.emplace_back());
      } else if (name == "L") {
        if (it.size() != 3) fail(it, "expected (L (pol ...) (pol ...))");
        v.lines.push_back({polar(it.child(1)), polar(it.child(2))});
      } else if (name == "mypos") {
        set_once(v.my_position_m, vec3(it, "mypos"), it, "mypos");
      } else if (name == "myorien") {
        set_once(v.my_orientation_rad, number(it.child(1), "myorien") * kDegToRad, it, "myorien");
      } else if (name == "ballpos") {
        set_once(v.ball_position_m, vec3(it, "ballpos"), it, "ballpos");
      } else if (const auto lm = index_in(kLandmarkNames, name)) {
        set_once(v.landmarks[*lm], polar(it.child(1)), it, name);
      } else {
        ++out_.unknown_fields;
      }
    }
  }

  void player(const SexpView& p, SeenPlayer& s) {
    for (auto it = p.first().next(); it.valid(); it = it.next()) {
      const std::string_view field = it.head();
      if (field == "team") {
        s.team = word(it.child(1), "player team");
      } else if (field == "id") {
        s.unum = integer(it.child(1), "player id");
      } else if (const auto part = index_in(kSeenPartNames, field)) {
        set_once(s.parts[*part], polar(it.child(1)), it, field);
      } else {
        ++out_.unknown_fields;
      }
    }
  }

  Percept& out_;
};

}  // namespace

std::optional<DecodeError> PerceptDecoder::decode(std::string_view payload, Percept& out) {
  out.clear();
  if (auto err = doc_.parse(payload, limits_)) return DecodeError{err->offset, std::move(err->message)};
  try {
    Decoder decoder(out);
    for (const SexpView p : doc_.root()) decoder.perceptor(p);
  } catch (const Failure& f) {
    return DecodeError{f.offset, f.message};
  }
  return std::nullopt;
}

}  // namespace ssl::server_bridge
