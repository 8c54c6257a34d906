#pragma once
// The scripted opponent of Keep-Away: it goes for the ball as its own world model sees it,
// facing it (the original's opponent ran a built-in behaviour of a closed binary, envs.md 3.6;
// this is the plainest stand-in for it). Until it has seen the ball it looks around standing.
#include "agent/decision/decision.hpp"
#include "agent/world/world_state.hpp"

namespace ssl::gym {

agent::Decision take_ball(const agent::WorldState& w);

}  // namespace ssl::gym
