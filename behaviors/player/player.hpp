#pragma once
// One robot's cycle above the network (DESIGN.md, "Data that flows through one agent cycle"):
// Percept -> WorldModel -> Decision (at decision points) -> behaviours -> JointCommands ->
// Action. The decision comes from a function (the heuristic strategy, a policy, or a test), so
// the same pipeline serves the binary, the tests and the benchmarks.
#include <functional>
#include <memory>
#include <string>

#include "agent/world/world_model.hpp"
#include "behaviors/skills/behaviour_registry.hpp"
#include "server_bridge/effector/action.hpp"
#include "server_bridge/percept/percept.hpp"

namespace ssl::behaviors {

using Decider = std::function<agent::Decision(const agent::WorldState&)>;

class Player {
 public:
  // `comm`: the layout of the communicator values in says, ours and our teammates' (a policy's
  // message size; none for the heuristic team).
  Player(int type, std::string team, const SkillParams& params, Decider decide, agent::CommLayout comm = {});

  // One cycle: the action to send for this percept.
  server_bridge::Action think(const server_bridge::Percept& percept);
  // A safe action after a failed cycle: every joint still (no beam, no say).
  server_bridge::Action safe_action() const;

  const agent::WorldState& world() const { return world_.state(); }
  const BehaviourRegistry& registry() const { return registry_; }
  const server_bridge::RobotModel& model() const { return *model_; }
  const agent::Decision& last_decision() const { return decision_; }
  void set_decider(Decider d) { decide_ = std::move(d); }
  // The robot was put upright at `team_pose` from outside (a trainer's agent move between
  // training episodes): like a beam, the pose is known, so self localization restarts there,
  // and whatever behaviour was running is dropped.
  void notify_moved(const agent::Pose2& team_pose) {
    world_.notify_beam(team_pose);
    registry_.restart();
  }

 private:
  const server_bridge::RobotModel* model_;
  const SkillParams* params_;
  agent::WorldModel world_;
  BehaviourRegistry registry_;
  Decider decide_;
  agent::CommLayout comm_;
  agent::Decision decision_;
  // The last cycle's commands (which the server applies before this cycle's) and targets.
  ControlHistory control_;
};

}  // namespace ssl::behaviors
