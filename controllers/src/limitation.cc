#include "glissade/controllers/limitation.h"

namespace glissade {

const char* toString(LimitationSource source) {
  switch (source) {
    case LimitationSource::kObstacle: return "obstacle";
    case LimitationSource::kJointLimit: return "joint_limit";
    case LimitationSource::kSingularity: return "singularity";
    case LimitationSource::kZone: return "zone";
  }
  return "unknown";
}

void LimitationSet::add(const Limitation& l) {
  if (count < kMaxLimitations) {
    items[count++] = l;
    return;
  }
  // full: keep the nearest limitations
  ++dropped;
  int farthest = 0;
  for (int i = 1; i < count; ++i) {
    if (items[i].distance > items[farthest].distance) farthest = i;
  }
  if (l.distance < items[farthest].distance) items[farthest] = l;
}

}  // namespace glissade
