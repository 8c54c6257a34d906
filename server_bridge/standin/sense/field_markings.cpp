#include "server_bridge/standin/sense/field_markings.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace ssl::standin {
namespace {

// Field 30 x 20, goal posts at |y| = GoalWidth/2 = 1.05 topped at GoalHeight 0.8, penalty area
// 1.8 deep and 6.0 wide, centre circle radius 2 (protocol.md 8).
constexpr double kHalfLength = 15.0;
constexpr double kHalfWidth = 10.0;
constexpr double kPostY = 1.05;
constexpr double kGoalHeight = 0.8;
constexpr double kPenaltyX = kHalfLength - 1.8;
constexpr double kPenaltyHalfWidth = 3.0;
constexpr double kCircleRadius = 2.0;

std::vector<FieldSegment> make_segments() {
  auto seg = [](double x0, double y0, double x1, double y1) {
    return FieldSegment{Eigen::Vector3d(x0, y0, 0), Eigen::Vector3d(x1, y1, 0)};
  };
  // Order and end-point direction as in the golden See messages: halfway line and goal lines
  // from -y to +y, sidelines from the right-hand corners towards -x, each penalty box's front line
  // from +y to -y and its two sides from the front line to the goal line, then the ring.
  std::vector<FieldSegment> s{
      seg(0, -kHalfWidth, 0, kHalfWidth),
      seg(-kHalfLength, -kHalfWidth, -kHalfLength, kHalfWidth),
      seg(kHalfLength, -kHalfWidth, kHalfLength, kHalfWidth),
      seg(kHalfLength, kHalfWidth, -kHalfLength, kHalfWidth),
      seg(kHalfLength, -kHalfWidth, -kHalfLength, -kHalfWidth),
      seg(-kPenaltyX, kPenaltyHalfWidth, -kPenaltyX, -kPenaltyHalfWidth),
      seg(-kPenaltyX, kPenaltyHalfWidth, -kHalfLength, kPenaltyHalfWidth),
      seg(-kPenaltyX, -kPenaltyHalfWidth, -kHalfLength, -kPenaltyHalfWidth),
      seg(kPenaltyX, kPenaltyHalfWidth, kPenaltyX, -kPenaltyHalfWidth),
      seg(kPenaltyX, kPenaltyHalfWidth, kHalfLength, kPenaltyHalfWidth),
      seg(kPenaltyX, -kPenaltyHalfWidth, kHalfLength, -kPenaltyHalfWidth),
  };
  // fieldring.rsg: the circle is a ring of chords; the golden see_groundtruth message of a robot
  // at (-5, 0) shows all of them, 10, counter-clockwise from (2, 0).
  for (std::size_t k = 0; k < kCentreCircleChords; ++k) {
    const double a0 = 2 * std::numbers::pi * static_cast<double>(k) / kCentreCircleChords;
    const double a1 = 2 * std::numbers::pi * static_cast<double>(k + 1) / kCentreCircleChords;
    s.push_back(seg(kCircleRadius * std::cos(a0), kCircleRadius * std::sin(a0), kCircleRadius * std::cos(a1),
                    kCircleRadius * std::sin(a1)));
  }
  return s;
}

}  // namespace

const std::array<Eigen::Vector3d, server_bridge::kLandmarkCount>& landmark_positions() {
  // Same order as server_bridge::Landmark: F1L F2L F1R F2R G1L G2L G1R G2R.
  static const std::array<Eigen::Vector3d, server_bridge::kLandmarkCount> positions{
      Eigen::Vector3d(-kHalfLength, kHalfWidth, 0),        Eigen::Vector3d(-kHalfLength, -kHalfWidth, 0),
      Eigen::Vector3d(kHalfLength, kHalfWidth, 0),         Eigen::Vector3d(kHalfLength, -kHalfWidth, 0),
      Eigen::Vector3d(-kHalfLength, kPostY, kGoalHeight),  Eigen::Vector3d(-kHalfLength, -kPostY, kGoalHeight),
      Eigen::Vector3d(kHalfLength, kPostY, kGoalHeight),   Eigen::Vector3d(kHalfLength, -kPostY, kGoalHeight)};
  return positions;
}

std::span<const FieldSegment> field_segments() {
  static const std::vector<FieldSegment> segments = make_segments();
  return segments;
}

}  // namespace ssl::standin
