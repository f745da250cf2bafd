// The thesis's collision-point model (Fig. 3.3): spheres along each capsule of a link, as both
// robot readers (YAML robot files and URDF) place them.
#pragma once

#include <vector>

#include "glissade/kinematics/robot_model.h"

namespace glissade {

// The most gaps between spheres one capsule may take: a link of 10 m at 1 mm. A longer capsule
// (a fuzzed URDF declared one of 1e98 m) would ask for memory without bound.
inline constexpr double kMostSphereGapsPerCapsule = 10000;

// Appends to `points` spheres of the capsule's radius along its axis, on link `link`, at most
// `step` [m] apart, both ends included; one sphere for a capsule of no length. Returns false,
// appending nothing, where that takes more than kMostSphereGapsPerCapsule gaps (or `step` is
// not positive); the caller names the file and field in its error.
bool placeSpheresAlongCapsule(int link, const CapsuleModel& capsule, double step,
                              std::vector<CollisionPointModel>* points);

}  // namespace glissade
