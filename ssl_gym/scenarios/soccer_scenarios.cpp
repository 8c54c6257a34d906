#include "ssl_gym/scenarios/soccer_scenarios.hpp"

#include <cmath>
#include <cstdlib>

#include "ssl_gym/match/match_env.hpp"
#include "ssl_gym/scenarios/taker.hpp"

namespace ssl::gym {

namespace {

const Eigen::Vector2d kBall(0.0, -8.7);

agent::Pose2 facing(const Eigen::Vector2d& at, const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = target - at;
  return {at, std::atan2(d.y(), d.x())};
}

SoccerTask three_learners(std::string name) {
  SoccerTask t;
  t.name = std::move(name);
  t.ball = kBall;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, -9), Eigen::Vector2d(-9, 9), Eigen::Vector2d(9, 9)}) {
    t.learners.push_back(facing(p, kBall));
  }
  t.time_limit_s = 100.0;
  return t;
}

std::vector<envs::ParamSpec> common_params() {
  using envs::ParamType;
  return {
      {"server", ParamType::kInt, 0, 0, 1,
       "0: ssl-standin (SSL_STANDIN or this build's), 1: rcssserver3d (SSL_RCSSSERVER3D)"},
      {"seed", ParamType::kInt, 0, 0, 2147483647.0, "the server's seed (stand-in)"},
      {"noise", ParamType::kBool, 1, 0, 1, "vision and beam noise (stand-in)"},
      {"time_limit_s", ParamType::kReal, 100, 1, 3600, "game time after which an episode is truncated"},
      {"max_episode_steps", ParamType::kInt, 500, 0, 1e7,
       "decision steps after which an episode is truncated"},
      {"min_decision_cycles", ParamType::kInt, static_cast<double>(behaviors::DecisionClock{}.min_cycles), 1,
       1000, "shortest decision, in 20 ms cycles"},
      {"max_decision_cycles", ParamType::kInt, static_cast<double>(behaviors::DecisionClock{}.max_cycles), 1,
       10000, "longest decision, in 20 ms cycles"},
      {"control", ParamType::kInt, 0, 0, 1,
       "0: the learners' actions, 1: the heuristic team (actions ignored)"},
      {"discount_cycles", ParamType::kInt, 0, 0, 100000,
       "the learner's discount applies once per this many 20 ms cycles of game time; 0: once per step"},
      {"notify_moved", ParamType::kBool, 0, 0, 1,
       "tell the players where a reset put them (an ssl-agent process is not told)"},
  };
}

MatchConfig config_from(SoccerTask task, const envs::ResolvedParams& p) {
  MatchConfig c;
  c.task = std::move(task);
  if (p.get_int("server") == 1) {
    c.server.kind = ServerCommand::Kind::kRcssserver3d;
    const char* exe = std::getenv("SSL_RCSSSERVER3D");
    c.server.executable = exe ? exe : "rcssserver3d";
  }
  c.server.seed = static_cast<std::uint64_t>(p.get_int("seed"));
  c.server.noise = p.get_bool("noise");
  c.task.time_limit_s = p.get_real("time_limit_s");
  c.max_episode_steps = p.get_int("max_episode_steps");
  c.min_decision_cycles = p.get_int("min_decision_cycles");
  c.max_decision_cycles = std::max(c.min_decision_cycles, p.get_int("max_decision_cycles"));
  c.heuristic_control = p.get_int("control") == 1;
  c.notify_moved = p.get_bool("notify_moved");
  c.discount_cycles = p.get_int("discount_cycles");
  return c;
}

}  // namespace

SoccerTask passing_task() { return three_learners("soccer/passing"); }

SoccerTask keepaway_task(const Eigen::Vector2d& taker) {
  SoccerTask t = three_learners("soccer/keepaway");
  t.opponents.push_back(facing(taker, kBall));
  t.opponent_decider = take_ball;
  t.opponent_ends_episode = true;
  return t;
}

void register_soccer_envs(envs::EnvRegistry& registry) {
  registry.add({"soccer/passing", "3 learners pass the ball on a simulated field (+1 per completed pass)",
                common_params(),
                [](const envs::ResolvedParams& p) { return std::make_unique<MatchEnv>(config_from(passing_task(), p)); },
                {}});
  registry.set_heuristic_params("soccer/passing", envs::EnvParams().set("control", 1));
  auto keepaway = common_params();
  keepaway.push_back({"taker_x", envs::ParamType::kReal, 0, -15, 15, "the taker's start x"});
  keepaway.push_back({"taker_y", envs::ParamType::kReal, 0, -10, 10, "the taker's start y"});
  registry.add({"soccer/keepaway",
                "3 keepers pass the ball away from a scripted taker (+1 per pass, -10 when it reaches the ball)",
                keepaway,
                [](const envs::ResolvedParams& p) {
                  return std::make_unique<MatchEnv>(
                      config_from(keepaway_task({p.get_real("taker_x"), p.get_real("taker_y")}), p));
                },
                {}});
  registry.set_heuristic_params("soccer/keepaway", envs::EnvParams().set("control", 1));
}

}  // namespace ssl::gym
