// A limitation: one forbidden half-space of end-effector velocities, as the filters see it.
#pragma once

#include <array>
#include <cstdint>

#include "glissade/kinematics/notation.h"

namespace glissade {

// Where a limitation comes from (for reporting; the filters treat all alike).
enum class LimitationSource : std::uint8_t {
  kObstacle,     // a point of a link near an obstacle (thesis eq. 1.8 / 3.11)
  kJointLimit,   // a joint near its position limit (eq. 3.1)
  kSingularity,  // a configuration near a singularity (eq. 3.2-3.4)
  kZone,         // a protection zone forbidding chosen velocity components
};

// Returns "obstacle", "joint_limit", "singularity" or "zone".
const char* toString(LimitationSource source);

// One limitation in end-effector velocity space. A command v moves into it when
// normal.dot(v) < rate; the half-space normal.dot(v) >= rate is admissible. The rate is zero
// for a static limitation, positive when a moving obstacle approaches (the arm must give way)
// and negative when it recedes.
struct Limitation {
  VectorT normal;                    // unit normal in task space, world-aligned [-]
  double rate = 0.0;                 // the least admissible normal.dot(v) [m/s or rad/s]
  double distance = 0.0;             // signed distance to the limitation [m or rad], < 0 inside
  double activation_distance = 0.0;  // the distance at which it starts to act [m or rad]
  LimitationSource source = LimitationSource::kObstacle;
  int index = -1;                    // the point, joint, singularity or zone it belongs to
  int other = -1;                    // the obstacle, for an obstacle limitation
};

// The most limitations one tick handles. The builder keeps the nearest ones when more are near.
inline constexpr int kMaxLimitations = 96;

// A fixed-capacity set of limitations: filled by the limitation builder, read by the filters, no allocation.
struct LimitationSet {
  std::array<Limitation, kMaxLimitations> items;
  int count = 0;
  int dropped = 0;  // limitations left out because the set was full (the farthest ones)

  void clear() {
    count = 0;
    dropped = 0;
  }
  // Adds a limitation; when full, replaces the farthest one if `l` is nearer.
  void add(const Limitation& l);
  const Limitation& operator[](int i) const { return items[i]; }
};

}  // namespace glissade
