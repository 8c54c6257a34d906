// Registry semantics without a server: get-up pre-empts, non-abortable behaviours finish,
// decision points, re-targeting.
#include <gtest/gtest.h>

#include "behaviors/skills/behaviour_registry.hpp"

namespace ssl::behaviors {
namespace {

using agent::BehaviourId;
using agent::Decision;

struct Probe : Behaviour {
  explicit Probe(std::string_view n, bool abortable, int duration) : n_(n), abortable_(abortable), duration_(duration) {}
  std::string_view name() const override { return n_; }
  void start(const SkillContext&, const Decision& d) override {
    ++starts;
    steps = 0;
    target = d.target.position;
  }
  void retarget(const Decision& d) override {
    ++retargets;
    target = d.target.position;
  }
  Status step(const SkillContext&, SkillOutput&) override { return ++steps >= duration_ ? Status::kDone : Status::kRunning; }
  bool abortable() const override { return abortable_ && steps < duration_; }
  std::string_view n_;
  bool abortable_;
  int duration_;
  int starts = 0, retargets = 0, steps = 0;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
};

struct Fixture {
  BehaviourRegistry reg;
  Probe* walk;
  Probe* kick;
  Probe* getup;
  agent::WorldState world;
  Fixture() {
    auto w = std::make_unique<Probe>("walk", true, 1000);
    auto k = std::make_unique<Probe>("kick", false, 5);
    auto g = std::make_unique<Probe>("getup", false, 3);
    walk = w.get();
    kick = k.get();
    getup = g.get();
    reg.add(BehaviourId::kWalkTo, std::move(w));
    reg.add(BehaviourId::kKickTo, std::move(k));
    reg.add(BehaviourId::kGetUp, std::move(g));
  }
  void step(const Decision& d) { reg.step(d, {world, default_skill_params(0), 0.02}); }
};

TEST(BehaviourRegistry, GetUpPreEmptsEverything) {
  Fixture f;
  f.step(Decision::kick_to({1, 0}, 0.5));
  EXPECT_EQ(f.reg.current(), BehaviourId::kKickTo);
  f.world.self.fall = agent::FallState::kFallenFront;
  f.step(Decision::kick_to({1, 0}, 0.5));
  EXPECT_EQ(f.reg.current(), BehaviourId::kGetUp) << "even a non-abortable kick gives way";
  EXPECT_EQ(f.reg.pre_emptions(), 1);
  EXPECT_FALSE(f.reg.decision_point());
  f.world.self.fall = agent::FallState::kUpright;
  f.step(Decision::walk_to({{2, 0}, 0}));
  EXPECT_EQ(f.reg.current(), BehaviourId::kGetUp) << "get-up is not abortable: it finishes";
  f.step(Decision::walk_to({{2, 0}, 0}));
  EXPECT_EQ(f.reg.status(), Status::kDone);
  f.step(Decision::walk_to({{2, 0}, 0}));
  EXPECT_EQ(f.reg.current(), BehaviourId::kWalkTo);
}

TEST(BehaviourRegistry, NonAbortableRunsToTheEnd) {
  Fixture f;
  f.step(Decision::kick_to({1, 0}, 0.5));
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(f.reg.decision_point());
    f.step(Decision::walk_to({{2, 0}, 0}));
    EXPECT_EQ(f.reg.current(), BehaviourId::kKickTo);
  }
  f.step(Decision::walk_to({{2, 0}, 0}));
  EXPECT_EQ(f.reg.status(), Status::kDone);
  EXPECT_TRUE(f.reg.decision_point());
  f.step(Decision::walk_to({{2, 0}, 0}));
  EXPECT_EQ(f.reg.current(), BehaviourId::kWalkTo);
}

TEST(BehaviourRegistry, AbortableIsRetargetedNotRestarted) {
  Fixture f;
  f.step(Decision::walk_to({{2, 0}, 0}));
  f.step(Decision::walk_to({{3, 1}, 0}));
  EXPECT_EQ(f.walk->starts, 1);
  EXPECT_EQ(f.walk->retargets, 1);
  EXPECT_EQ(f.walk->target, Eigen::Vector2d(3, 1));
  EXPECT_TRUE(f.reg.decision_point());
  f.step(Decision::kick_to({1, 0}, 0.5));
  EXPECT_EQ(f.reg.current(), BehaviourId::kKickTo) << "abortable: the new decision takes over at once";
}

// After a restart (the robot was moved by a trainer) a kick in motion is dropped: the next
// decision runs at once, and even the same kick starts afresh.
TEST(BehaviourRegistry, RestartDropsEvenANonAbortableBehaviour) {
  Fixture f;
  f.step(Decision::kick_to({1, 0}, 0.5));
  ASSERT_FALSE(f.reg.decision_point());
  f.reg.restart();
  EXPECT_TRUE(f.reg.decision_point());
  f.step(Decision::walk_to({{2, 0}, 0}));
  EXPECT_EQ(f.reg.current(), BehaviourId::kWalkTo);
  f.step(Decision::kick_to({1, 0}, 0.5));
  f.reg.restart();
  f.step(Decision::kick_to({1, 0}, 0.5));
  EXPECT_EQ(f.kick->starts, 3);
}

// A finished kick stays finished while the same decision is held, and starts again when a
// fresh decision picks it once more (what a learned player's next decision means).
TEST(BehaviourRegistry, AFreshDecisionRestartsAFinishedBehaviour) {
  Fixture f;
  const Decision kick = Decision::kick_to({1, 0}, 0.5);
  for (int i = 0; i < 5; ++i) f.step(kick);
  ASSERT_EQ(f.reg.status(), Status::kDone);
  f.step(kick);
  f.step(kick);
  EXPECT_EQ(f.kick->starts, 1) << "held: done stays done";
  Decision again = kick;
  again.fresh = true;
  f.step(again);
  EXPECT_EQ(f.kick->starts, 2);
  EXPECT_EQ(f.reg.status(), Status::kRunning);
  f.step(again);  // a running behaviour is not restarted, fresh or not
  EXPECT_EQ(f.kick->starts, 2);
}

TEST(BehaviourRegistry, UnknownBehaviourFallsBackToStandWhenPresent) {
  Fixture f;
  f.step(Decision{BehaviourId::kDribbleTo, {}, 0, {}});
  EXPECT_EQ(f.kick->starts + f.walk->starts, 0);
}

}  // namespace
}  // namespace ssl::behaviors
