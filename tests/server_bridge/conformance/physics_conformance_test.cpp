// The stand-in's physics against the real server's traces (tests/fixtures/.../traces): the
// same joint commands must give the same outcomes, within the tolerances the project set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics_replay.hpp"

namespace ssl::standin {
namespace {

using server_bridge::JointId;
using server_bridge::index_of;
using testing::PhysicsReplay;
using testing::Sample;
using testing::TraceFile;

std::string hj_column(JointId id) { return "hj_" + std::string(server_bridge::perceptor_name(id)); }

struct Replayed {
  TraceFile real;
  std::vector<Sample> ours;
};

Replayed replay(const std::string& name, int type = 0) {
  TraceFile real(name + ".percepts.csv");
  PhysicsReplay r(name, type);
  auto ours = r.run(real.size());
  return {std::move(real), std::move(ours)};
}

// Largest |ours - real| HJ difference from `from_cycle` on, over the joints the type has.
double worst_joint_error(const Replayed& r, int from_cycle, JointId* worst_joint = nullptr, int* worst_cycle = nullptr) {
  double worst = 0;
  JointId at_joint{};
  int at_cycle = 0;
  for (std::size_t row = 0; row < r.real.size(); ++row) {
    if (r.real.cycle(row) < from_cycle) continue;
    for (std::size_t j = 0; j < server_bridge::kJointCount; ++j) {
      const auto id = static_cast<JointId>(j);
      const auto real = r.real.number(row, hj_column(id));
      if (!real) continue;
      const double e = std::abs(r.ours[row].joint_deg[j] - *real);
      if (e > worst) {
        worst = e;
        at_joint = id;
        at_cycle = r.real.cycle(row);
      }
    }
  }
  if (worst_joint) *worst_joint = at_joint;
  if (worst_cycle) *worst_cycle = at_cycle;
  std::printf("figure: worst HJ error %.3f deg (%s, cycle %d)\n", worst,
              std::string(server_bridge::perceptor_name(at_joint)).c_str(), at_cycle);
  return worst;
}

TEST(PhysicsConformance, StandStillStaysUpright) {
  const Replayed r = replay("stand_still");
  JointId joint{};
  int cycle = 0;
  EXPECT_LT(worst_joint_error(r, 20, &joint, &cycle), 1.0)
      << server_bridge::perceptor_name(joint) << " at cycle " << cycle;
  for (std::size_t row = 0; row < r.real.size(); ++row) {
    if (r.real.cycle(row) < 40) continue;
    const auto z = r.real.number(row, "mypos_z");
    if (!z) continue;
    EXPECT_NEAR(r.ours[row].head_m.z(), *z, 0.01) << "cycle " << r.real.cycle(row);
    EXPECT_NEAR(r.ours[row].head_m.x(), *r.real.number(row, "mypos_x"), 0.02) << "cycle " << r.real.cycle(row);
    EXPECT_NEAR(r.ours[row].heading_deg, *r.real.number(row, "myorien"), 1.0);
  }
  const Sample& last = r.ours.back();
  EXPECT_NEAR(last.acc.z(), 9.81, 0.05);
  ASSERT_EQ(last.touching.size(), 2u);
  EXPECT_TRUE(last.touching[0] && last.touching[1]);
  EXPECT_NEAR(last.force_z[0] + last.force_z[1], 45.2, 1.0);  // the robot's weight on two feet
}

TEST(PhysicsConformance, HeadSweepFollowsTheCommandedVelocity) {
  const Replayed r = replay("head_sweep");
  JointId joint{};
  int cycle = 0;
  EXPECT_LT(worst_joint_error(r, 20, &joint, &cycle), 1.0)
      << server_bridge::perceptor_name(joint) << " at cycle " << cycle;
}

TEST(PhysicsConformance, ArmSwingHitsTheStopsAsRecorded) {
  const Replayed r = replay("arm_swing");
  JointId joint{};
  int cycle = 0;
  EXPECT_LT(worst_joint_error(r, 20, &joint, &cycle), 1.0)
      << server_bridge::perceptor_name(joint) << " at cycle " << cycle;
}

TEST(PhysicsConformance, CrouchKeepsHeightAndStandsBackUp) {
  const Replayed r = replay("crouch");
  JointId joint{};
  int cycle = 0;
  EXPECT_LT(worst_joint_error(r, 20, &joint, &cycle), 1.0)
      << server_bridge::perceptor_name(joint) << " at cycle " << cycle;
  for (std::size_t row = 0; row < r.real.size(); ++row) {
    const auto z = r.real.number(row, "mypos_z");
    if (!z || r.real.cycle(row) < 40) continue;
    EXPECT_NEAR(r.ours[row].head_m.z(), *z, 0.02) << "cycle " << r.real.cycle(row);
  }
}

TEST(PhysicsConformance, ForwardFallWithinTenCyclesOfTheRealOne) {
  const Replayed r = replay("fall_forward");
  auto first_below = [&](auto height_of, double z) {
    for (std::size_t row = 0; row < r.real.size(); ++row) {
      if (r.real.cycle(row) < 20) continue;
      const auto h = height_of(row);
      if (h && *h < z) return r.real.cycle(row);
    }
    return -1;
  };
  for (const double z : {0.3, 0.15}) {
    const int real = first_below([&](std::size_t row) { return r.real.number(row, "mypos_z"); }, z);
    const int ours = first_below([&](std::size_t row) { return std::optional<double>(r.ours[row].head_m.z()); }, z);
    ASSERT_GT(real, 0);
    ASSERT_GT(ours, 0) << "the stand-in robot did not fall below " << z;
    std::printf("figure: head below %.2f m at cycle %d (real %d)\n", z, ours, real);
    EXPECT_LE(std::abs(ours - real), 10) << "head below " << z << " m: real cycle " << real << ", ours " << ours;
  }
  EXPECT_LT(r.ours.back().head_m.z(), 0.15);  // lying on the ground at the end
}

double distance_after(const Replayed& r, int cycles_after_kick, bool ours) {
  // The kick is the trainer command; find the first row whose ball has left the centre.
  const auto start = r.real.row_of_cycle(19);
  const auto row = r.real.row_of_cycle(r.real.cycle(*start) + cycles_after_kick);
  if (!row) return -1;
  if (ours) return r.ours[*row].ball_m.x();
  // The real ball position is sampled on vision cycles only: take the nearest.
  for (std::size_t d = 0; d < 3; ++d) {
    for (const std::size_t k : {*row + d, *row - d}) {
      if (k < r.real.size()) {
        if (const auto x = r.real.number(k, "ballpos_x")) return *x;
      }
    }
  }
  return -1;
}

TEST(PhysicsConformance, BallRollDistance) {
  for (const char* name : {"ball_roll", "ball_roll_fast"}) {
    const Replayed r = replay(name);
    for (const int cycles : {60, 120, 240}) {
      const double real = distance_after(r, cycles, false);
      const double ours = distance_after(r, cycles, true);
      ASSERT_GT(real, 0.1) << name;
      std::printf("figure: %s after %d cycles: %.3f m (real %.3f m)\n", name, cycles, ours, real);
      EXPECT_NEAR(ours, real, 0.1 * real) << name << " after " << cycles << " cycles";
    }
  }
}

TEST(PhysicsConformance, BallDropBounces) {
  const Replayed r = replay("ball_drop");
  // Apexes of the bounces: local maxima of the ball height after the first contact.
  auto apexes = [](const std::vector<double>& z) {
    std::vector<double> out;
    bool falling = true;
    for (std::size_t i = 1; i + 1 < z.size(); ++i) {
      if (falling && z[i] < z[i - 1] && z[i] <= z[i + 1]) falling = false;
      if (!falling && z[i] >= z[i - 1] && z[i] > z[i + 1] && z[i] > 0.06) {
        out.push_back(z[i]);
        falling = true;
      }
    }
    return out;
  };
  std::vector<double> real_z, our_z;
  for (std::size_t row = 0; row < r.real.size(); ++row) {
    if (r.real.cycle(row) < 20) continue;
    if (const auto z = r.real.number(row, "ballpos_z")) {
      real_z.push_back(*z);
      our_z.push_back(r.ours[row].ball_m.z());  // sampled on the same cycles as the real one
    }
  }
  const auto real = apexes(real_z);
  const auto ours = apexes(our_z);
  ASSERT_GE(real.size(), 2u);
  ASSERT_GE(ours.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    std::printf("figure: bounce %zu apex %.3f m (real %.3f m)\n", i, ours[i], real[i]);
    EXPECT_NEAR(ours[i] - 0.042, real[i] - 0.042, 0.15 * (real[i] - 0.042)) << "bounce " << i;
  }
}

TEST(PhysicsConformance, Type4ToesMoveAndCarryWeight) {
  const Replayed r = replay("type4_toes", 4);
  JointId joint{};
  int cycle = 0;
  EXPECT_LT(worst_joint_error(r, 20, &joint, &cycle), 1.0)
      << server_bridge::perceptor_name(joint) << " at cycle " << cycle;
  const auto row = r.real.row_of_cycle(40);
  ASSERT_TRUE(row);
  ASSERT_EQ(r.ours[*row].touching.size(), 4u);
  for (std::size_t t = 0; t < 4; ++t) EXPECT_TRUE(r.ours[*row].touching[t]) << "sensor " << t;
}

}  // namespace
}  // namespace ssl::standin
