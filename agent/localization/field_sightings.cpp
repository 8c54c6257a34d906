#include "agent/localization/field_sightings.hpp"

#include "agent/field/field_geometry.hpp"

namespace ssl::agent {

void collect_field_sightings(const server_bridge::VisionPercept& vision, const ViewGeometry& view,
                             server_bridge::Side side, FieldSightings& out) {
  out.clear();
  for (std::size_t i = 0; i < server_bridge::kLandmarkCount; ++i) {
    if (!vision.landmarks[i]) continue;
    const auto id = static_cast<server_bridge::Landmark>(i);
    out.landmarks.push_back({id, landmark_for(side, id).head<2>(), view.egocentric(*vision.landmarks[i]).head<2>()});
  }
  for (const auto& line : vision.lines) {
    out.line_points.push_back(view.egocentric(line.a).head<2>());
    out.line_points.push_back(view.egocentric(line.b).head<2>());
  }
}

}  // namespace ssl::agent
