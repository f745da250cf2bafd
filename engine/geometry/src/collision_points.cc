#include "glissade/geometry/collision_points.h"

#include <algorithm>
#include <cmath>

namespace glissade {

bool placeSpheresAlongCapsule(int link, const CapsuleModel& capsule, double step,
                              std::vector<CollisionPointModel>* points) {
  const Eigen::Vector3d axis_L = capsule.p_L_b - capsule.p_L_a;
  const double length = axis_L.norm();
  if (length < 1e-12) {
    points->push_back({link, capsule.p_L_a, capsule.radius});
    return true;
  }
  if (!(step > 0.0 && length / step <= kMostSphereGapsPerCapsule)) return false;
  const int gaps = std::max(1, static_cast<int>(std::ceil(length / step - 1e-9)));
  for (int k = 0; k <= gaps; ++k) {
    const double t = static_cast<double>(k) / gaps;
    points->push_back({link, capsule.p_L_a + t * axis_L, capsule.radius});
  }
  return true;
}

}  // namespace glissade
