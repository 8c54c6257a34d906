// CI games: two heuristic teams on the in-process stand-in in sync mode, each agent on its own
// thread running the same loop as ssl-agent, 3 v 3 with the CI mix and 11 v 11 with start.sh's.
// Asserts: every agent joins and plays to the end without a failed cycle or a disconnect, every
// robot is beamed into its own half before the kick-off, the play modes follow the game (the
// kick-off is kicked before the referee would drop the ball, and a player of the awarded team
// goes to the ball in every set piece), and the ball is moved by the teams' kicks.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "behaviors/player/agent_loop.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"
#include "server_bridge/standin/rules/rule_params.hpp"
#include "solo_robot.hpp"

namespace ssl::behaviors {
namespace {

using namespace std::chrono_literals;
using server_bridge::PlayMode;

// Target game length, bounded by the wall time CI can give it on a 2-core machine.
constexpr double kGameSeconds = 120;

bool is_set_piece(PlayMode m) {
  switch (m) {
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickOffRight:
    case PlayMode::kKickInLeft:
    case PlayMode::kKickInRight:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kCornerKickRight:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kGoalKickRight:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kFreeKickRight:
    case PlayMode::kDirectFreeKickLeft:
    case PlayMode::kDirectFreeKickRight:
      return true;
    default:
      return false;
  }
}

// The team a set piece is awarded to.
server_bridge::Side awarded_to(PlayMode m) {
  switch (m) {
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickInLeft:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kDirectFreeKickLeft:
      return server_bridge::Side::kLeft;
    default:
      return server_bridge::Side::kRight;
  }
}

// How near the ball a player of the awarded team must come for the set piece to count as taken
// up: the kick stands 0.15-0.18 m behind the ball, its approach passes well within this.
constexpr double kTakerReachM = 1.0;

// A set piece as the monitor saw it: from its first look to the first look in another mode.
struct SetPiece {
  PlayMode mode;
  double start_s, end_s = -1;  // -1: still running when the game ended
  double nearest_taker_m = 1e9;  // closest a player of the awarded team came to the ball
};

struct GameRecord {
  double game_s = 0, wall_s = 0;
  bool kicked_off = false;
  int beamed = 0;
  std::set<PlayMode> modes;
  std::vector<SetPiece> set_pieces;
  double min_ball_x = 0, max_ball_x = 0;
  int score_left = 0, score_right = 0;
  std::vector<AgentLoopResult> agents;
};

GameRecord play(const Formation& formation, const std::vector<std::vector<int>>& types,
                std::chrono::seconds wall_budget) {
  testing::InProcessServer server{standin::SimulationOptions{}};
  server_bridge::MonitorOptions mo;
  mo.connect.port = server.monitor_port();
  auto monitor = server_bridge::MonitorClient::open(mo);
  EXPECT_TRUE(monitor) << monitor.error().message;
  GameRecord rec;
  if (!monitor) return rec;
  const std::size_t players = types[0].size() + types[1].size();
  std::atomic<bool> stop{false};
  rec.agents.resize(players);
  std::vector<std::thread> threads;
  bool monitor_ok = true;
  for (int team = 0; team < 2; ++team)
    for (std::size_t i = 0; i < types[static_cast<std::size_t>(team)].size(); ++i) {
      AgentLoopOptions o;
      o.port = server.agent_port();
      o.team = team == 0 ? "Alpha" : "Beta";
      o.unum = static_cast<int>(i) + 1;
      o.type = types[static_cast<std::size_t>(team)][i];
      o.sync = true;
      o.formation = &formation;
      const auto slot = team == 0 ? i : types[0].size() + i;
      threads.emplace_back([o, slot, &rec, &stop] { rec.agents[slot] = run_agent(o, stop); });
      // Spawning robots apart in time, as the league's start scripts do. The monitor is read
      // meanwhile: those already in play the game on as fast as they answer (sync mode), and
      // the stand-in drops a monitor that leaves megabytes of updates unread.
      for (int k = 0; k < 5 && monitor_ok; ++k) {
        std::this_thread::sleep_for(10ms);
        monitor_ok = monitor->poll().has_value();
      }
    }
  EXPECT_TRUE(monitor_ok) << "the monitor was dropped while the agents joined";

  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<SetPiece> open_piece;
  PlayMode last_mode = PlayMode::kUnknown;
  while (monitor_ok && std::chrono::steady_clock::now() - wall_start < wall_budget) {
    std::this_thread::sleep_for(20ms);
    if (!monitor->poll()) break;
    const auto& st = monitor->state();
    const PlayMode mode = st.game().play_mode;
    rec.modes.insert(mode);
    rec.game_s = st.game().time_s;
    if (!rec.kicked_off && st.truth().robots.size() == players && mode == PlayMode::kBeforeKickOff) {
      std::this_thread::sleep_for(300ms);  // let everyone beam
      if (!monitor->poll()) break;
      // BeforeKickOff: every robot beamed into its own half (global frame: left team at x < 0).
      for (const auto& r : monitor->state().truth().robots) {
        const bool own_half = r.side == server_bridge::Side::kLeft ? r.torso_m.x() < 0 : r.torso_m.x() > 0;
        if (!own_half) {
          ADD_FAILURE() << (r.side == server_bridge::Side::kLeft ? "left" : "right") << " unum " << r.unum
                        << " at x " << r.torso_m.x();
        }
        ++rec.beamed;
      }
      EXPECT_TRUE(monitor->send(server_bridge::trainer::kick_off(server_bridge::Side::kLeft)));
      rec.kicked_off = true;
      continue;
    }
    if (mode != last_mode) {
      if (open_piece) {
        open_piece->end_s = rec.game_s;
        rec.set_pieces.push_back(*open_piece);
        open_piece.reset();
      }
      if (is_set_piece(mode)) open_piece = SetPiece{mode, rec.game_s};
      last_mode = mode;
    }
    if (open_piece && st.truth().ball_m) {
      const Eigen::Vector2d ball = st.truth().ball_m->head<2>();
      for (const auto& r : st.truth().robots)
        if (r.side == awarded_to(open_piece->mode))
          open_piece->nearest_taker_m =
              std::min(open_piece->nearest_taker_m, (r.torso_m.head<2>() - ball).norm());
    }
    if (const auto& b = st.truth().ball_m) {
      rec.min_ball_x = std::min(rec.min_ball_x, b->x());
      rec.max_ball_x = std::max(rec.max_ball_x, b->x());
    }
    if (rec.game_s >= kGameSeconds) break;
  }
  if (open_piece) rec.set_pieces.push_back(*open_piece);
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  stop = true;
  for (auto& t : threads) t.join();
  rec.score_left = monitor->state().game().score_left;
  rec.score_right = monitor->state().game().score_right;
  return rec;
}

// What every CI game must show, whatever its size.
void expect_a_game(const GameRecord& rec, std::size_t players) {
  std::printf(
      "CI game: %.1f s of game in %.1f s wall, score %d:%d, ball x range [%.2f, %.2f] m, %zu play modes\n",
      rec.game_s, rec.wall_s, rec.score_left, rec.score_right, rec.min_ball_x, rec.max_ball_x,
      rec.modes.size());
  int kicks = 0;
  const std::size_t per_team = players / 2;
  for (std::size_t i = 0; i < rec.agents.size(); ++i) {
    const auto& r = rec.agents[i];
    std::printf(
        "  %s %d: %llu cycles, %llu failed, %d kicks, %d get-ups, think p50 %.3f ms p99 %.3f ms, end: %s\n",
        i < per_team ? "Alpha" : "Beta", r.unum, static_cast<unsigned long long>(r.cycles),
        static_cast<unsigned long long>(r.failed_cycles), r.kicks, r.get_ups, 1e3 * r.think.quantile(0.5),
        1e3 * r.think.quantile(0.99), r.end_reason.c_str());
    EXPECT_TRUE(r.joined) << r.end_reason;
    EXPECT_EQ(r.failed_cycles, 0u);
    EXPECT_EQ(r.end_reason, "stopped") << "an agent lost its connection";
    EXPECT_GT(r.cycles, 1000u);
    kicks += r.kicks;
  }
  EXPECT_TRUE(rec.kicked_off);
  EXPECT_EQ(rec.beamed, static_cast<int>(players));
  EXPECT_TRUE(rec.modes.count(PlayMode::kKickOffLeft));
  EXPECT_TRUE(rec.modes.count(PlayMode::kPlayOn)) << "the kick-off was never taken";
  EXPECT_GT(rec.game_s, 30.0) << "the game barely ran";
  EXPECT_GT(kicks, 0) << "nobody kicked";
  // Every set piece is taken up: a player of the awarded team goes to the ball. Whether it
  // kicks before the referee drops the ball (RuleDropBallTime after the set piece began, when
  // nobody has touched it) depends on how far it had to walk, and the approach takes 5-20 s, so
  // that is printed rather than asserted. The kick-off, whose taker stands at the ball, must be
  // kicked in time.
  const double drop_s = standin::RuleParams{}.drop_ball_time;
  int in_time = 0;
  for (const auto& p : rec.set_pieces) {
    const double lasted = (p.end_s < 0 ? rec.game_s : p.end_s) - p.start_s;
    const bool kicked_in_time = p.end_s >= 0 && lasted < drop_s - 0.5;
    in_time += kicked_in_time;
    std::printf("  %s at %.1f s: %s after %.1f s, the awarded team's nearest player %.2f m from the ball\n",
                std::string(server_bridge::play_mode_name(p.mode)).c_str(), p.start_s,
                p.end_s < 0      ? "still running"
                : kicked_in_time ? "kicked"
                                 : "dropped",
                lasted, p.nearest_taker_m);
    if (p.end_s >= 0 || lasted >= drop_s - 0.5) {
      EXPECT_LT(p.nearest_taker_m, kTakerReachM)
          << server_bridge::play_mode_name(p.mode) << " at " << p.start_s << " s: nobody went to take it";
    }
    if (p.mode == PlayMode::kKickOffLeft || p.mode == PlayMode::kKickOffRight) {
      EXPECT_TRUE(kicked_in_time) << "the kick-off at " << p.start_s << " s was not kicked within " << drop_s
                                  << " s";
    }
  }
  std::printf("  set pieces kicked before the drop ball: %d of %zu\n", in_time, rec.set_pieces.size());
  // The kicks carry the ball toward a goal: 4.4-12.8 m from the centre along x over the runs
  // of the Release build (the kick-off's short kick alone about 3 m). The bound is loose, for
  // the sanitizer build plays fewer seconds in the same wall time.
  const double max_ball_dx = std::max(-rec.min_ball_x, rec.max_ball_x);
  std::printf("  ball travelled at most %.2f m from the centre along x\n", max_ball_dx);
  EXPECT_GT(max_ball_dx, 1.0) << "the kicks did not move the ball toward either goal";
}

TEST(CiGame, ThreeVersusThreeInSyncMode) {
  const Formation formation = load_formation(SSL_BEHAVIORS_TEST_DATA "/formation_3v3.xml");
  const GameRecord rec = play(formation, testing::ci_game_types(), 100s);
  expect_a_game(rec, 6);
}

TEST(CiGame, ElevenVersusElevenInSyncMode) {
  // start.sh's mix and the shipped formation with its goalie.
  const GameRecord rec = play(default_formation(), testing::full_team_types(), 240s);
  expect_a_game(rec, 22);
}

}  // namespace
}  // namespace ssl::behaviors
