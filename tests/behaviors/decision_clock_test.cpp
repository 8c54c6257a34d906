// The one rule by which the match environment and ssl-agent --policy decide again, checked
// cycle by cycle against the bounds, and the MIN:MAX text ssl-agent reads it from.
#include "behaviors/team/decision_clock.hpp"

#include <gtest/gtest.h>

namespace ssl::behaviors {
namespace {

TEST(DecisionClock, IsDueAtTheLongestDecisionWhateverTheBehaviourDoes) {
  const DecisionClock clock{10, 100};
  EXPECT_FALSE(clock.due(99, Status::kRunning));
  EXPECT_TRUE(clock.due(100, Status::kRunning));
  EXPECT_TRUE(clock.due(250, Status::kRunning));
  EXPECT_TRUE(clock.expired(100));
  EXPECT_FALSE(clock.expired(99));
}

TEST(DecisionClock, IsNeverDueBeforeTheShortestDecision) {
  const DecisionClock clock{10, 100};
  for (int elapsed = 0; elapsed < 10; ++elapsed) {
    EXPECT_FALSE(clock.due(elapsed, Status::kDone)) << elapsed;
    EXPECT_FALSE(clock.due(elapsed, Status::kRunning)) << elapsed;
  }
}

TEST(DecisionClock, IsDueWhenTheBehaviourIsDoneAfterTheShortestDecision) {
  const DecisionClock clock{10, 100};
  EXPECT_TRUE(clock.due(10, Status::kDone));
  EXPECT_TRUE(clock.due(57, Status::kDone));
}

// A walk is abortable on every cycle but reports running until it arrives: that is no reason
// to decide again, or the policy would be asked every cycle.
TEST(DecisionClock, AnAbortableBehaviourThatIsNotDoneIsNotDue) {
  const DecisionClock clock{10, 100};
  for (int elapsed = 10; elapsed < 100; ++elapsed) EXPECT_FALSE(clock.due(elapsed, Status::kRunning)) << elapsed;
}

TEST(DecisionClock, EqualBoundsDecideOnAFixedPeriod) {
  const DecisionClock clock{5, 5};
  EXPECT_FALSE(clock.due(4, Status::kDone));
  EXPECT_TRUE(clock.due(5, Status::kRunning));
}

TEST(DecisionClock, BoundsThatMakeNoSenseAreNamed) {
  EXPECT_FALSE(DecisionClock{}.invalid());
  EXPECT_FALSE((DecisionClock{1, 1}.invalid()));
  const auto zero = DecisionClock{0, 10}.invalid();
  ASSERT_TRUE(zero);
  EXPECT_NE(zero->find("at least 1"), std::string::npos) << *zero;
  const auto inverted = DecisionClock{20, 10}.invalid();
  ASSERT_TRUE(inverted);
  EXPECT_NE(inverted->find("shorter than the shortest"), std::string::npos) << *inverted;
}

TEST(DecisionClock, ParsesMinColonMax) {
  const auto c = parse_decision_cycles("10:100");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->min_cycles, 10);
  EXPECT_EQ(c->max_cycles, 100);
  const auto one = parse_decision_cycles("1:1");
  ASSERT_TRUE(one) << one.error();
}

TEST(DecisionClock, RefusesMalformedOrInconsistentText) {
  struct Case {
    const char* text;
    const char* says;
  };
  for (const Case& c : {Case{"", "expected MIN:MAX"}, Case{"10", "expected MIN:MAX"},
                        Case{"10:", "whole numbers"}, Case{":100", "whole numbers"},
                        Case{"a:b", "whole numbers"}, Case{"10:100x", "whole numbers"},
                        Case{"1.5:10", "whole numbers"}, Case{"10:100:5", "whole numbers"},
                        Case{"0:10", "at least 1"}, Case{"-3:10", "at least 1"},
                        Case{"100:10", "shorter than the shortest"}, Case{"99999999999:1", "whole numbers"}}) {
    const auto r = parse_decision_cycles(c.text);
    ASSERT_FALSE(r) << c.text;
    EXPECT_NE(r.error().find(c.says), std::string::npos) << c.text << ": " << r.error();
    EXPECT_NE(r.error().find(std::string("'") + c.text + "'"), std::string::npos) << r.error();
  }
}

}  // namespace
}  // namespace ssl::behaviors
