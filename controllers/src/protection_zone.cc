#include "glissade/controllers/protection_zone.h"

namespace glissade {

bool ProtectionZone::contains(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_Z = X_W_Z.inverse() * p_W;
  if (region == ZoneRegion::kSphere) return p_Z.norm() <= radius;
  return (p_Z.cwiseAbs() - half_extents).maxCoeff() <= 0.0;
}

}  // namespace glissade
