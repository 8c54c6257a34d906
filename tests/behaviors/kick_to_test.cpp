// KickTo's judgement of the ball's placement, without a server: standing still before a kick it
// averages the ball as seen and kicks only when that lies within the kick's own
// placement_tolerance_m of the placement (the approach's kick_tolerance_m when it has none),
// and it stops to judge only with the ball not too far ahead.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/skills/kick_to.hpp"
#include "server_bridge/robot/robot_model.hpp"
#include "skills_xml.hpp"

namespace ssl::behaviors {
namespace {

struct Outcome {
  int kicks = 0, refused = 0;
};

// A robot standing on the long kick's spot, lined up, with the ball seen `offset` (x forward,
// y left) from where the kick wants it, for `cycles` cycles.
Outcome judge(double placement_tolerance_m, const Eigen::Vector2d& offset, int cycles = 300) {
  SkillParams params = default_skill_params(0);
  KickParams& kick = params.kicks.back();
  kick.placement_tolerance_m = placement_tolerance_m;
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine engine(fk, params);
  KickTo kick_to(engine, params);
  agent::WorldState w;
  // The ball is close, so KickTo keeps its first foot, the right: the ball lies to the right
  // and the kick faces angle_rad to the left of the target's direction (+x).
  const double heading = -kick.angle_rad;
  const Eigen::Vector2d facing(std::cos(heading), std::sin(heading)), normal(-facing.y(), facing.x());
  const Eigen::Vector2d ball(0, 0);
  w.self.pose = {ball - facing * kick.ball_forward_m + normal * kick.ball_side_m, heading};
  w.ball.position = ball;
  w.ball.known = true;
  w.ball.seen_this_cycle = true;
  w.ball.relative = Eigen::Vector2d(kick.ball_forward_m, -kick.ball_side_m) + offset;
  const agent::Decision d = agent::Decision::kick_to({10, 0}, 0.5);
  const SkillContext ctx{w, params, 0.02};
  kick_to.start(ctx, d);
  SkillOutput out;
  for (int i = 0; i < cycles && kick_to.kicks_started() == 0; ++i) kick_to.step(ctx, out);
  return {kick_to.kicks_started(), kick_to.placements_refused()};
}

TEST(KickTo, KicksABallWithinTheApproachsTolerance) {
  const SkillParams& params = default_skill_params(0);
  ASSERT_GT(params.kicks.back().min_distance_m, 5.0 - 1e-9) << "the long kick is the last";
  ASSERT_EQ(params.kicks.back().placement_tolerance_m, 0) << "type 0's long kick has no tolerance of its own";
  ASSERT_NEAR(params.approach.kick_tolerance_m, 0.03, 1e-9);
  const Outcome exact = judge(0, {0, 0});
  EXPECT_EQ(exact.kicks, 1);
  EXPECT_EQ(exact.refused, 0);
  const Outcome off = judge(0, {0, 0.02});
  EXPECT_EQ(off.kicks, 1) << "2 cm off is within 3 cm";
  EXPECT_EQ(off.refused, 0);
}

TEST(KickTo, RefusesABallOutsideTheKicksOwnTolerance) {
  const Outcome off = judge(0.015, {0, 0.02});
  EXPECT_EQ(off.kicks, 0) << "2 cm off is outside 1.5 cm";
  EXPECT_GE(off.refused, 1);
  const Outcome close = judge(0.015, {0, 0.01});
  EXPECT_EQ(close.kicks, 1);
  EXPECT_EQ(close.refused, 0);
}

// The alignment stops only with the ball at most KickTo::kFurthestAheadM beyond its placement,
// even within the tolerance: the stop's steps do not close a ball too far ahead, and the kicks
// mis-hit one sooner than one too close.
TEST(KickTo, DoesNotStopWithTheBallTooFarAhead) {
  const Outcome ahead = judge(0, {0.015, 0});
  EXPECT_EQ(ahead.kicks, 0) << "1.5 cm further ahead is within 3 cm but beyond 1 cm";
  EXPECT_EQ(ahead.refused, 0) << "no stop to refuse";
  const Outcome short_of = judge(0, {-0.015, 0});
  EXPECT_EQ(short_of.kicks, 1) << "1.5 cm short of the placement stops and kicks";
}

TEST(KickTo, APlacementToleranceIsReadAndChecked) {
  auto kick = [](std::string_view extra) {
    return testing::skills_xml(
        std::string(R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" )"
                    R"(ball_side_m="0.07")") +
        std::string(extra) + R"(><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></kick>)");
  };
  EXPECT_EQ(parse_skill_params(kick(""), "default.xml").kicks.at(0).placement_tolerance_m, 0);
  EXPECT_EQ(parse_skill_params(kick(R"( placement_tolerance_m="0.015")"), "own.xml")
                .kicks.at(0)
                .placement_tolerance_m,
            0.015);
  EXPECT_THROW(parse_skill_params(kick(R"( placement_tolerance_m="-0.01")"), "negative.xml"), std::exception);
  EXPECT_THROW(parse_skill_params(kick(R"( placement_tolerance_m="1")"), "wide.xml"), std::exception);
}

}  // namespace
}  // namespace ssl::behaviors
