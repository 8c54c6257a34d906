#pragma once
// A pose computed from the landmarks of one See alone, without any prior: the 2D rigid motion
// that best maps the seen relative positions onto the known field positions (least squares,
// closed form). It needs two landmarks; it starts self localization and recovers it after a
// kidnap (beam, referee repositioning).
#include <optional>
#include <span>

#include "agent/field/pose2.hpp"
#include "agent/localization/field_sightings.hpp"

namespace ssl::agent {

std::optional<Pose2> pose_from_landmarks(std::span<const LandmarkSighting> landmarks);

}  // namespace ssl::agent
