// Three seeded standard normals as a vector, for random directions (the synthetic operators'
// detours and perception noise, the stress sweep's directions and turns). Apart from
// portable_random.h, which stays free of Eigen for the portable-seeds test.
#pragma once

#include <Eigen/Core>

#include "glissade/sim/portable_random.h"

namespace glissade {

// standardNormal drawn for x, then y, then z (as the arguments of one call they would be drawn
// in whatever order the compiler evaluates them).
inline Eigen::Vector3d standardNormalVector(RandomEngine& engine) {
  const double x = standardNormal(engine);
  const double y = standardNormal(engine);
  const double z = standardNormal(engine);
  return Eigen::Vector3d(x, y, z);
}

}  // namespace glissade
