#include "glissade/geometry/collision_world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <BulletCollision/BroadphaseCollision/btDbvt.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "glissade/geometry/bullet_shapes.h"
#include "signed_distance.h"

namespace glissade {
namespace {

// Pose of a capsule's own frame (origin at its centre, z along its axis) in its link frame.
Eigen::Isometry3d capsuleFrame(const CapsuleModel& c) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = 0.5 * (c.p_L_a + c.p_L_b);
  const Eigen::Vector3d axis = c.p_L_b - c.p_L_a;
  if (axis.norm() > 1e-12) {
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
                     .toRotationMatrix();
  }
  return X;
}

// Collects the obstacle indices of the leaves a query volume touches.
struct LeafCollector : btDbvt::ICollide {
  std::vector<int>* hits = nullptr;
  void Process(const btDbvtNode* leaf) override {
    hits->push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(leaf->data)));
  }
};

// The gap between two axis-aligned boxes (0 when they touch or overlap): a lower bound of the
// distance between any two sets they contain.
double boxGap(const btVector3& lo_a, const btVector3& hi_a, const btVector3& lo_b,
              const btVector3& hi_b) {
  double gap2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double apart = std::max({0.0, lo_b[k] - hi_a[k], lo_a[k] - hi_b[k]});
    gap2 += apart * apart;
  }
  return std::sqrt(gap2);
}

}  // namespace

struct CollisionWorld::Impl {
  const RobotModel& robot;
  std::vector<std::unique_ptr<btConvexShape>> obstacle_shapes;
  std::vector<btTransform> obstacle_poses;
  std::vector<btDbvtNode*> leaves;
  btDbvt tree;
  btAlignedObjectArray<const btDbvtNode*> stack;
  std::vector<int> hits;
  // the clearance's branch and bound: pairs of arm geometry and obstacle, with the gap between
  // their bounding boxes [m]
  struct Candidate {
    double gap;
    int geometry;
    int obstacle;
  };
  std::vector<Candidate> candidates;

  // The signed distances computed since the arm and each obstacle last moved, per pair of arm
  // geometry and obstacle: a simulation measures the clearance of the pose that its next tick's
  // query starts from, so the near pairs are computed once. Every change of pose starts a new
  // epoch; a pair's distance is current if computed in or after the epochs of the last changes
  // of the arm and of its obstacle.
  struct Known {
    std::uint64_t epoch = 0;  // when it was computed (0: never)
    ShapeDistance d;
  };
  std::uint64_t epoch = 1;
  std::uint64_t arm_moved = 1;
  std::vector<std::uint64_t> obstacle_moved;
  std::vector<Known> known_capsules;  // [capsule * obstacles + obstacle]
  std::vector<Known> known_points;    // [point * obstacles + obstacle]

  std::vector<std::unique_ptr<btCapsuleShapeZ>> capsule_shapes;
  std::vector<Eigen::Isometry3d> X_L_capsule;
  std::vector<btTransform> capsule_poses;
  std::vector<std::unique_ptr<btSphereShape>> point_shapes;
  std::vector<btTransform> point_poses;
  // the link poses of the last setArmPose(); each geometry's poses are formed from them when a
  // query first needs them (a tick queries one geometry: the other costs nothing)
  std::vector<Eigen::Isometry3d> X_W_L;
  std::uint64_t capsules_placed = 0;  // the epoch each geometry was last placed in (0: never)
  std::uint64_t points_placed = 0;

  explicit Impl(const RobotModel& r) : robot(r) {}
  ~Impl() {
    for (btDbvtNode* leaf : leaves) tree.remove(leaf);
  }

  btDbvtVolume obstacleVolume(int i) const {
    btVector3 lo, hi;
    obstacle_shapes[i]->getAabb(obstacle_poses[i], lo, hi);
    return btDbvtVolume::FromMM(lo, hi);
  }

  const btConvexShape& armShape(ArmGeometry g, int index) const {
    if (g == ArmGeometry::kCapsules) return *capsule_shapes[index];
    return *point_shapes[index];
  }
  const btTransform& armPose(ArmGeometry g, int index) const {
    return g == ArmGeometry::kCapsules ? capsule_poses[index] : point_poses[index];
  }

  // The signed distance of arm geometry `g`'s piece `index` to obstacle `obstacle`, computed
  // unless it is current; updatePoses(g) first.
  const ShapeDistance& distance(ArmGeometry g, int index, int obstacle) {
    std::vector<Known>& known = g == ArmGeometry::kCapsules ? known_capsules : known_points;
    Known& k = known[static_cast<std::size_t>(index) * obstacle_shapes.size() + obstacle];
    if (k.epoch < arm_moved || k.epoch < obstacle_moved[obstacle]) {
      k.d = signedDistance(armShape(g, index), armPose(g, index), *obstacle_shapes[obstacle],
                           obstacle_poses[obstacle]);
      k.epoch = epoch;
    }
    return k.d;
  }

  // Brings the poses of geometry `g` up to the last setArmPose().
  void updatePoses(ArmGeometry g, const std::vector<ArmCapsule>& capsules) {
    if (g == ArmGeometry::kCapsules && capsules_placed < arm_moved) {
      for (std::size_t i = 0; i < capsules.size(); ++i) {
        capsule_poses[i] = toBt(X_W_L[capsules[i].link] * X_L_capsule[i]);
      }
      capsules_placed = epoch;
    } else if (g == ArmGeometry::kPoints && points_placed < arm_moved) {
      for (std::size_t i = 0; i < robot.points.size(); ++i) {
        const CollisionPointModel& p = robot.points[i];
        point_poses[i] = btTransform(btMatrix3x3::getIdentity(), toBt(X_W_L[p.link] * p.p_L));
      }
      points_placed = epoch;
    }
  }
};

CollisionWorld::CollisionWorld(const RobotModel& robot, std::vector<ObstacleModel> obstacles)
    : obstacles_(std::move(obstacles)),
      v_W_obstacles_(obstacles_.size(), Eigen::Vector3d::Zero()),
      w_W_obstacles_(obstacles_.size(), Eigen::Vector3d::Zero()),
      capsules_(armCapsules(robot)),
      impl_(std::make_unique<Impl>(robot)) {
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    impl_->obstacle_shapes.push_back(makeObstacleShape(obstacles_[i]));
    impl_->obstacle_poses.push_back(toBt(obstacles_[i].X_W_O));
    impl_->leaves.push_back(impl_->tree.insert(impl_->obstacleVolume(static_cast<int>(i)),
                                               reinterpret_cast<void*>(static_cast<std::intptr_t>(i))));
  }
  for (const ArmCapsule& c : capsules_) {
    const double length = (c.capsule.p_L_b - c.capsule.p_L_a).norm();
    impl_->capsule_shapes.push_back(std::make_unique<btCapsuleShapeZ>(c.capsule.radius, length));
    impl_->X_L_capsule.push_back(capsuleFrame(c.capsule));
  }
  impl_->capsule_poses.resize(capsules_.size());
  for (const CollisionPointModel& p : robot.points) {
    impl_->point_shapes.push_back(std::make_unique<btSphereShape>(p.radius));
  }
  impl_->point_poses.resize(robot.points.size());
  impl_->X_W_L.assign(robot.link_count(), Eigen::Isometry3d::Identity());
  impl_->hits.reserve(obstacles_.size());
  impl_->candidates.reserve(std::max(capsules_.size(), robot.points.size()) * obstacles_.size());
  impl_->stack.reserve(128);
  impl_->obstacle_moved.assign(obstacles_.size(), 1);
  impl_->known_capsules.resize(capsules_.size() * obstacles_.size());
  impl_->known_points.resize(robot.points.size() * obstacles_.size());
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::setArmPose(const KinematicsData& kinematics) {
  // the same poses again (a simulation measures the pose that its next tick starts from): the
  // placed geometry stays valid
  const std::size_t links = impl_->X_W_L.size();
  bool same = true;
  for (std::size_t i = 0; i < links && same; ++i) {
    same = impl_->X_W_L[i].matrix() == kinematics.X_W_L[i].matrix();
  }
  if (same) return;
  impl_->arm_moved = ++impl_->epoch;
  std::copy_n(kinematics.X_W_L.begin(), links, impl_->X_W_L.begin());
}

void CollisionWorld::setObstaclePose(int i, const Eigen::Isometry3d& X_W_O) {
  obstacles_[i].X_W_O = X_W_O;
  impl_->obstacle_poses[i] = toBt(X_W_O);
  impl_->obstacle_moved[i] = ++impl_->epoch;
  btDbvtVolume volume = impl_->obstacleVolume(i);
  impl_->tree.update(impl_->leaves[i], volume);
}

void CollisionWorld::setObstacleVelocity(int i, const Eigen::Vector3d& v_W,
                                         const Eigen::Vector3d& w_W) {
  v_W_obstacles_[i] = v_W;
  w_W_obstacles_[i] = w_W;
}

GeometryDistance CollisionWorld::distance(ArmGeometry geometry, int index, int obstacle) const {
  impl_->updatePoses(geometry, capsules_);  // a cache: the answer is that of the last setArmPose()
  const ShapeDistance& d = impl_->distance(geometry, index, obstacle);
  GeometryDistance out;
  out.link = geometry == ArmGeometry::kCapsules ? capsules_[index].link
                                                 : impl_->robot.points[index].link;
  out.geometry = index;
  out.obstacle = obstacle;
  out.distance = d.valid ? d.distance : kNoDistance;
  out.p_W_arm = toEigen(d.p_W_a);
  out.p_W_obstacle = toEigen(d.p_W_b);
  out.n_W = toEigen(d.n_W_ba);
  // a moving obstacle: the velocity of its witness point
  out.v_W_obstacle = v_W_obstacles_[obstacle] +
                     w_W_obstacles_[obstacle].cross(out.p_W_obstacle - obstacles_[obstacle].X_W_O.translation());
  return out;
}

void CollisionWorld::queryDistances(ArmGeometry geometry, double cull_distance,
                                    bool protected_only, std::vector<GeometryDistance>* out) {
  query(geometry, [cull_distance](int) { return cull_distance; }, protected_only, out);
}

void CollisionWorld::queryDistances(ArmGeometry geometry, const std::vector<double>& cull_distances,
                                    bool protected_only, std::vector<GeometryDistance>* out) {
  query(geometry, [&cull_distances](int g) { return cull_distances[g]; }, protected_only, out);
}

template <typename Cull>
void CollisionWorld::query(ArmGeometry geometry, Cull cull, bool protected_only,
                           std::vector<GeometryDistance>* out) {
  out->clear();
  impl_->updatePoses(geometry, capsules_);
  const int count = geometry == ArmGeometry::kCapsules ? static_cast<int>(capsules_.size())
                                                       : static_cast<int>(impl_->robot.points.size());
  LeafCollector collector;
  collector.hits = &impl_->hits;
  for (int g = 0; g < count; ++g) {
    const double reach = cull(g);
    const btVector3 grow(reach, reach, reach);
    btVector3 lo, hi;
    impl_->armShape(geometry, g).getAabb(impl_->armPose(geometry, g), lo, hi);
    const btDbvtVolume volume = btDbvtVolume::FromMM(lo - grow, hi + grow);
    impl_->hits.clear();
    impl_->tree.collideTVNoStackAlloc(impl_->tree.m_root, volume, impl_->stack, collector);
    for (int o : impl_->hits) {
      if (protected_only && !obstacles_[o].is_protected) continue;
      out->push_back(distance(geometry, g, o));
    }
  }
}

CollisionWorld::Clearance CollisionWorld::clearance(ArmGeometry geometry, double horizon) {
  impl_->updatePoses(geometry, capsules_);
  const int count = geometry == ArmGeometry::kCapsules ? static_cast<int>(capsules_.size())
                                                       : static_cast<int>(impl_->robot.points.size());
  std::vector<Impl::Candidate>& candidates = impl_->candidates;
  candidates.clear();
  LeafCollector collector;
  collector.hits = &impl_->hits;
  const btVector3 grow(horizon, horizon, horizon);
  for (int g = 0; g < count; ++g) {
    btVector3 lo, hi;
    impl_->armShape(geometry, g).getAabb(impl_->armPose(geometry, g), lo, hi);
    impl_->hits.clear();
    impl_->tree.collideTVNoStackAlloc(impl_->tree.m_root, btDbvtVolume::FromMM(lo - grow, hi + grow),
                                      impl_->stack, collector);
    for (int o : impl_->hits) {
      const btDbvtVolume& box = impl_->leaves[o]->volume;
      const double gap = boxGap(lo, hi, box.Mins(), box.Maxs());
      if (gap < horizon) candidates.push_back({gap, g, o});
    }
  }
  // nearest boxes first, in a total order (so the pairs computed do not depend on the sort's
  // algorithm); std::sort works in place: no allocation
  std::sort(candidates.begin(), candidates.end(),
            [](const Impl::Candidate& a, const Impl::Candidate& b) {
              if (a.gap != b.gap) return a.gap < b.gap;
              if (a.geometry != b.geometry) return a.geometry < b.geometry;
              return a.obstacle < b.obstacle;
            });
  Clearance c{horizon, horizon};
  for (const Impl::Candidate& k : candidates) {
    // boxes apart bound the distance from below; touching boxes bound nothing (the shapes may
    // overlap by any depth), so those pairs, first in the order, are all computed
    if (k.gap > 0.0 && k.gap >= c.protected_only) break;  // protected_only >= any
    const bool is_protected = obstacles_[k.obstacle].is_protected;
    if (!is_protected && k.gap > 0.0 && k.gap >= c.any) continue;
    const ShapeDistance& d = impl_->distance(geometry, k.geometry, k.obstacle);
    if (!d.valid) continue;
    c.any = std::min(c.any, d.distance);
    if (is_protected) c.protected_only = std::min(c.protected_only, d.distance);
  }
  return c;
}

const char* toString(ObstacleShape shape) {
  switch (shape) {
    case ObstacleShape::kBox: return "box";
    case ObstacleShape::kSphere: return "sphere";
    case ObstacleShape::kCylinder: return "cylinder";
    case ObstacleShape::kCapsule: return "capsule";
    case ObstacleShape::kHull: return "hull";
  }
  return "unknown";
}

}  // namespace glissade
