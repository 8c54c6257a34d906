#include "server_bridge/standin/sense/view_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace ssl::standin {

server_bridge::Polar to_polar(const Eigen::Vector3d& p) {
  // The server computes atan2(y, x) - 90 deg because the NAO's forward is +y; atan2(-x, y) is
  // the same angle already normalised to (-180, 180].
  return {p.norm(), std::atan2(-p.x(), p.y()), std::atan2(p.z(), std::hypot(p.x(), p.y()))};
}

bool in_view_angles(const server_bridge::Polar& p, const ViewCone& cone) {
  return std::abs(p.horizontal_rad) <= cone.half_horizontal_rad && std::abs(p.vertical_rad) <= cone.half_vertical_rad;
}

bool in_view(const server_bridge::Polar& p, const ViewCone& cone) {
  return p.distance_m > cone.min_distance_m && in_view_angles(p, cone);
}

std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> clip_segment_to_view(const Eigen::Vector3d& a,
                                                                                const Eigen::Vector3d& b,
                                                                                const ViewCone& cone) {
  if (in_view(to_polar(a), cone) && in_view(to_polar(b), cone)) return std::pair{a, b};

  // Parametric (Liang-Barsky) clipping of a + t (b - a), t in [0, 1], against half-spaces
  // f(p) >= 0 with f linear: each bounds t from one side.
  const double th = std::tan(cone.half_horizontal_rad);
  const double tv = std::tan(cone.half_vertical_rad);
  auto left = [&](const Eigen::Vector3d& p) { return p.y() * th + p.x(); };
  auto right = [&](const Eigen::Vector3d& p) { return p.y() * th - p.x(); };
  auto bottom = [&](const Eigen::Vector3d& p) { return p.y() * tv + p.z(); };
  auto top = [&](const Eigen::Vector3d& p) { return p.y() * tv - p.z(); };
  auto near = [&](const Eigen::Vector3d& p) { return p.y() - cone.near_plane_m; };
  const std::array<double, 5> fa{left(a), right(a), bottom(a), top(a), near(a)};
  const std::array<double, 5> fb{left(b), right(b), bottom(b), top(b), near(b)};

  double t0 = 0;
  double t1 = 1;
  int enter = -1;  // the plane that cut each end, or -1
  int leave = -1;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    if (fa[i] < 0 && fb[i] < 0) return std::nullopt;
    if (fa[i] < 0) {
      const double t = fa[i] / (fa[i] - fb[i]);
      if (t > t0) {
        t0 = t;
        enter = static_cast<int>(i);
      }
    }
    if (fb[i] < 0) {
      const double t = fa[i] / (fa[i] - fb[i]);
      if (t < t1) {
        t1 = t;
        leave = static_cast<int>(i);
      }
    }
  }
  if (t0 >= t1) return std::nullopt;
  const Eigen::Vector3d ab = b - a;
  std::pair<Eigen::Vector3d, Eigen::Vector3d> out{a + t0 * ab, a + t1 * ab};
  // When both ends are cut at the view's edges, the server lists the two crossings in the order
  // it tests the edges (top, bottom, left, right), not along the segment (SenseLine).
  constexpr std::array<int, 4> kEdgeRank{2, 3, 1, 0};  // left, right, bottom, top
  if (enter >= 0 && enter < 4 && leave >= 0 && leave < 4 &&
      kEdgeRank[static_cast<std::size_t>(leave)] < kEdgeRank[static_cast<std::size_t>(enter)]) {
    std::swap(out.first, out.second);
  }
  return out;
}

}  // namespace ssl::standin
