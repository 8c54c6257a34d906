#include "server_bridge/net/trainer_command.hpp"

#include <numbers>

#include "server_bridge/codec/sexp_writer.hpp"

namespace ssl::server_bridge::trainer {
namespace {

std::string_view team_word(Side side) { return side == Side::kRight ? "Right" : "Left"; }

void who(SexpWriter& w, int unum, Side side) { w.pair("unum", unum).pair("team", team_word(side)); }

void vec(SexpWriter& w, const Eigen::Vector3d& v) { w.number(v.x()).number(v.y()).number(v.z()); }

}  // namespace

double move_angle_deg(double heading_rad) { return heading_rad * 180.0 / std::numbers::pi - 90.0; }

std::string play_mode(PlayMode mode) {
  std::string out;
  SexpWriter(out).open("playMode").atom(play_mode_name(mode)).close();
  return out;
}

std::string kick_off(Side side) {
  std::string out;
  SexpWriter(out).open("kickOff").atom(side == Side::kUnknown ? "None" : team_word(side)).close();
  return out;
}

std::string ball_position(const Eigen::Vector3d& p) {
  std::string out;
  SexpWriter w(out);
  w.open("ball").open("pos");
  vec(w, p);
  w.close().close();
  return out;
}

std::string ball_velocity(const Eigen::Vector3d& v) {
  std::string out;
  SexpWriter w(out);
  w.open("ball").open("vel");
  vec(w, v);
  w.close().close();
  return out;
}

std::string ball_state(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  std::string out;
  SexpWriter w(out);
  w.open("ball").open("pos");
  vec(w, p);
  w.close().open("vel");
  vec(w, v);
  w.close().close();
  return out;
}

std::string agent_position(int unum, Side side, const Eigen::Vector3d& torso_m) {
  std::string out;
  SexpWriter w(out);
  w.open("agent");
  who(w, unum, side);
  w.open("pos");
  vec(w, torso_m);
  w.close().close();
  return out;
}

std::string agent_move(int unum, Side side, const Eigen::Vector3d& torso_m, double heading_rad) {
  std::string out;
  SexpWriter w(out);
  w.open("agent");
  who(w, unum, side);
  w.open("move");
  vec(w, torso_m);
  w.number(move_angle_deg(heading_rad)).close().close();
  return out;
}

std::string select(int unum, Side side) {
  std::string out;
  SexpWriter w(out);
  w.open("select");
  who(w, unum, side);
  w.close();
  return out;
}
std::string select_none() { return "(select (unum -1))"; }
std::string select_next() { return "(select)"; }

std::string kill(int unum, Side side) {
  std::string out;
  SexpWriter w(out);
  w.open("kill");
  who(w, unum, side);
  w.close();
  return out;
}
std::string kill_selected() { return "(kill)"; }

std::string repos(int unum, Side side) {
  std::string out;
  SexpWriter w(out);
  w.open("repos");
  who(w, unum, side);
  w.close();
  return out;
}
std::string repos_selected() { return "(repos)"; }
std::string drop_ball() { return "(dropBall)"; }

std::string game_time(double time_s) {
  std::string out;
  SexpWriter(out).open("time").number(time_s < 0 ? 0.0 : time_s).close();
  return out;
}

std::string score(int left, int right) {
  std::string out;
  SexpWriter(out).open("score").pair("left", left).pair("right", right).close();
  return out;
}

std::string request_full_state() { return "(reqfullstate)"; }
std::string kill_sim() { return "(killsim)"; }

}  // namespace ssl::server_bridge::trainer
