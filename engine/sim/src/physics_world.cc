#include "glissade/sim/physics_world.h"

#include "glissade/geometry/bullet_shapes.h"

#include <algorithm>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>

namespace glissade {
namespace {

// A link within this of an obstacle touches it: the position-holding servo rests a pressing
// link on the surface rather than in it [m].
constexpr double kTouchDistance = 1e-5;

// Collision groups: links only collide with obstacles.
constexpr int kObstacleGroup = 1;
constexpr int kLinkGroup = 2;

}  // namespace

struct PhysicsWorld::Impl {
  const RobotModel& robot;
  double period;
  int substeps;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  // The motors and contacts are solved together as one mixed LCP (Dantzig), exactly: the
  // default sequential-impulse solver stops after 10 iterations, short of convergence on a
  // 6-joint chain, and let a held UR5 wrist drift at 0.02 rad/s while the other joints moved
  // (found by `glissade stress`); it is also slower at the iterations that would converge.
  btDantzigSolver dantzig;
  btMultiBodyMLCPConstraintSolver solver{&dantzig};
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;  // capsules, compounds, obstacles
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::vector<std::unique_ptr<btCollisionObject>> obstacles;
  std::vector<std::pair<int, int>> excused;  // (link, obstacle) overlapping since the start
  std::vector<int> bullet_link;  // bullet_link[link]: the multibody's link index (chain order)
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;

  explicit Impl(const RobotModel& r) : robot(r) {}
  ~Impl() {
    for (auto& m : motors) world->removeMultiBodyConstraint(m.get());
    for (auto& o : obstacles) world->removeCollisionObject(o.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    if (body) world->removeMultiBody(body.get());
  }
};

PhysicsWorld::PhysicsWorld(const RobotModel& robot, const std::vector<ObstacleModel>& obstacles,
                           double period, int substeps)
    : impl_(std::make_unique<Impl>(robot)) {
  Impl& w = *impl_;
  w.period = period;
  w.substeps = std::max(1, substeps);
  w.world = std::make_unique<btMultiBodyDynamicsWorld>(&w.dispatcher, &w.broadphase, &w.solver,
                                                       &w.configuration);
  // contact pairs in proxy order, not in the order of heap addresses: the same run on every
  // thread and in every process (addresses differ between malloc arenas)
  w.world->getDispatchInfo().m_deterministicOverlappingPairs = true;
  w.world->setGravity(btVector3(0, 0, -9.81));

  // the arm: a fixed base at the world origin, one revolute or prismatic joint per link, the
  // links in chain order (Bullet's link c is chain[c])
  const int n = robot.dof();
  const std::vector<int> chain = chainLinks(robot);
  const int links = static_cast<int>(chain.size());
  w.bullet_link.assign(links, 0);
  w.body = std::make_unique<btMultiBody>(links, 0.0, btVector3(0, 0, 0), true, false);
  w.body->setBaseWorldTransform(btTransform::getIdentity());
  Eigen::Vector3d parent_com = Eigen::Vector3d::Zero();
  for (int c = 0; c < links; ++c) {
    const int i = chain[c];
    w.bullet_link[i] = c;
    const JointModel& j = linkJoint(robot, i);
    const LinkModel& l = robot.links[i];
    const double mass = std::max(l.mass, 1e-3);
    // Bullet takes principal moments in the link frame; off-diagonal terms are dropped
    Eigen::Vector3d inertia = l.I_com.diagonal();
    if (inertia.maxCoeff() <= 0) inertia = Eigen::Vector3d::Constant(1e-4);
    inertia = inertia.cwiseMax(1e-6);
    // an independent joint's Bullet position is q (the axis carries the sign); a coupled
    // joint's is sign * q[leader] (theta less its offset)
    const double axis_z = i < n ? j.sign : 1.0;
    if (j.type == JointType::kPrismatic) {
      const Eigen::Isometry3d X_zero =
          j.X_parent_joint * Eigen::Translation3d(0.0, 0.0, j.offset);
      const Eigen::Quaterniond R_parent_this(X_zero.linear());
      w.body->setupPrismatic(c, mass, toBt(inertia), c - 1, toBt(R_parent_this.inverse()),
                             btVector3(0, 0, axis_z), toBt(X_zero.translation() - parent_com),
                             toBt(l.p_L_com), true);
    } else {
      const Eigen::Isometry3d X_zero =
          j.X_parent_joint * Eigen::AngleAxisd(j.offset, Eigen::Vector3d::UnitZ());
      const Eigen::Quaterniond R_parent_this(X_zero.linear());
      w.body->setupRevolute(c, mass, toBt(inertia), c - 1, toBt(R_parent_this.inverse()),
                            btVector3(0, 0, axis_z), toBt(X_zero.translation() - parent_com),
                            toBt(l.p_L_com), true);
    }
    parent_com = l.p_L_com;
  }
  w.body->finalizeMultiDof();
  w.body->setLinearDamping(0);
  w.body->setAngularDamping(0);
  w.body->setHasSelfCollision(false);
  w.body->setUseGyroTerm(true);
  w.world->addMultiBody(w.body.get());

  // link colliders: the capsules, in the link's centre-of-mass frame
  for (int i = 0; i < links; ++i) {
    auto compound = std::make_unique<btCompoundShape>();
    for (const CapsuleModel& c : robot.links[i].capsules) {
      const Eigen::Vector3d axis = c.p_L_b - c.p_L_a;
      auto capsule = std::make_unique<btCapsuleShapeZ>(c.radius, axis.norm());
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = 0.5 * (c.p_L_a + c.p_L_b) - robot.links[i].p_L_com;
      if (axis.norm() > 1e-12) {
        X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
                         .toRotationMatrix();
      }
      compound->addChildShape(toBt(X), capsule.get());
      w.shapes.push_back(std::move(capsule));
    }
    const int b = w.bullet_link[i];
    auto collider = std::make_unique<btMultiBodyLinkCollider>(w.body.get(), b);
    collider->setCollisionShape(compound.get());
    w.shapes.push_back(std::move(compound));
    w.world->addCollisionObject(collider.get(), kLinkGroup, kObstacleGroup);
    w.body->getLink(b).m_collider = collider.get();
    w.colliders.push_back(std::move(collider));
    // velocity motor with the joint's torque limit (a coupled joint's: its own servo, which
    // follows its leader's reference)
    auto motor = std::make_unique<btMultiBodyJointMotor>(
        w.body.get(), b, 0.0, linkJoint(robot, i).torque_max * period / w.substeps);
    w.world->addMultiBodyConstraint(motor.get());
    w.motors.push_back(std::move(motor));
  }

  // obstacles: static, or kinematic when scripted
  for (const ObstacleModel& o : obstacles) {
    auto shape = makeObstacleShape(o);
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(toBt(o.X_W_O));
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    w.world->addCollisionObject(object.get(), kObstacleGroup, kLinkGroup);
    w.shapes.push_back(std::move(shape));
    w.obstacles.push_back(std::move(object));
  }
  contacts_.assign(obstacles.size(), false);
  q_ = VectorQ::Zero(n);
  q_ref_ = VectorQ::Zero(n);
  qd_ = VectorQ::Zero(n);
  qd_ref_ = VectorQ::Zero(n);
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::setState(const VectorQ& q, const VectorQ& qd) {
  Impl& w = *impl_;
  for (int i = 0; i < w.robot.link_count(); ++i) {
    const int leader = linkCoordinate(w.robot, i);
    const double rate = i < w.robot.dof() ? 1.0 : linkJoint(w.robot, i).sign;
    w.body->setJointPos(w.bullet_link[i], rate * q[leader]);
    w.body->setJointVel(w.bullet_link[i], rate * qd[leader]);
  }
  w.body->forwardKinematics(w.scratch_q, w.scratch_v);
  w.body->updateCollisionObjectWorldTransforms(w.scratch_q, w.scratch_v);
  w.world->performDiscreteCollisionDetection();
  readState();
  q_ref_ = q_;
  qd_ref_ = qd_;
  updateContacts();
}

void PhysicsWorld::excuseOverlaps() {
  Impl& w = *impl_;
  const int manifolds = w.dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    btPersistentManifold* manifold = w.dispatcher.getManifoldByIndexInternal(m);
    bool overlapping = false;
    for (int p = 0; p < manifold->getNumContacts() && !overlapping; ++p) {
      overlapping = manifold->getContactPoint(p).getDistance() < 0.0;
    }
    if (!overlapping) continue;
    manifold->clearManifold();  // or the solver would still push on its points once
    for (std::size_t o = 0; o < w.obstacles.size(); ++o) {
      for (std::size_t l = 0; l < w.colliders.size(); ++l) {
        const btCollisionObject* a = manifold->getBody0();
        const btCollisionObject* b = manifold->getBody1();
        const bool pair = (a == w.obstacles[o].get() && b == w.colliders[l].get()) ||
                          (b == w.obstacles[o].get() && a == w.colliders[l].get());
        if (!pair) continue;
        // the obstacle's side of the check: the link colliders' own override ignores the list
        w.obstacles[o]->setIgnoreCollisionCheck(w.colliders[l].get(), true);
        w.excused.emplace_back(static_cast<int>(l), static_cast<int>(o));
      }
    }
  }
}

void PhysicsWorld::releaseExcused() {
  // a pair collides again once no point of it overlaps
  Impl& w = *impl_;
  struct Overlap : btCollisionWorld::ContactResultCallback {
    bool found = false;
    btScalar addSingleResult(btManifoldPoint& p, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      found = found || p.getDistance() < 0.0;
      return 0;
    }
  };
  for (std::size_t k = 0; k < w.excused.size();) {
    const auto [l, o] = w.excused[k];
    Overlap overlap;
    w.world->contactPairTest(w.colliders[l].get(), w.obstacles[o].get(), overlap);
    if (overlap.found) {
      ++k;
      continue;
    }
    w.obstacles[o]->setIgnoreCollisionCheck(w.colliders[l].get(), false);
    w.excused.erase(w.excused.begin() + static_cast<std::ptrdiff_t>(k));
  }
}

void PhysicsWorld::step(const VectorQ& qd_target) {
  Impl& w = *impl_;
  const int n = w.robot.dof();
  // the reference velocity moves toward the command along a straight line in joint space, as
  // fast as the joints' acceleration limits let the leading joint go
  double fraction = 1.0;
  for (int i = 0; i < n; ++i) {
    const double change = std::abs(qd_target[i] - qd_ref_[i]);
    if (change > 0.0) fraction = std::min(fraction, w.robot.joints[i].qdd_max * w.period / change);
  }
  qd_ref_ += fraction * (qd_target - qd_ref_);
  for (int i = 0; i < n; ++i) {
    // the servo: the reference, plus what closes the gap to the position it adds up to
    q_ref_[i] = q_[i] + std::clamp(q_ref_[i] + qd_ref_[i] * w.period - q_[i], -kMaxFollowingError,
                                   kMaxFollowingError);
    w.motors[i]->setVelocityTarget(qd_ref_[i] + kPositionGain * (q_ref_[i] - q_[i] - qd_ref_[i] * w.period));
  }
  for (int i = n; i < w.robot.link_count(); ++i) {
    // a coupled joint's servo: its leader's reference, times the coupling
    const double rate = linkJoint(w.robot, i).sign;
    const int leader = linkCoordinate(w.robot, i);
    // (its following error bounded as the leaders' are)
    const double p = w.body->getJointPos(w.bullet_link[i]);
    const double gap = std::clamp(rate * q_ref_[leader] - p, -kMaxFollowingError, kMaxFollowingError);
    w.motors[i]->setVelocityTarget(rate * qd_ref_[leader] +
                                   kPositionGain * (gap - rate * qd_ref_[leader] * w.period));
  }
  const double h = w.period / w.substeps;
  w.world->stepSimulation(w.period, w.substeps, h);
  readState();
  if (!w.excused.empty()) releaseExcused();
  updateContacts();
}

void PhysicsWorld::setObstaclePose(int i, const Eigen::Isometry3d& X_W_O) {
  impl_->obstacles[i]->setWorldTransform(toBt(X_W_O));
  impl_->obstacles[i]->setInterpolationWorldTransform(toBt(X_W_O));
}

Eigen::Isometry3d PhysicsWorld::linkPose(int i) const {
  const Impl& w = *impl_;
  // the multibody keeps the centre-of-mass frame; the link frame is offset by the CoM
  Eigen::Isometry3d X_W_com = toEigen(w.colliders[i]->getWorldTransform());
  Eigen::Isometry3d X = X_W_com;
  X.translation() = X_W_com * (-w.robot.links[i].p_L_com);
  return X;
}

void PhysicsWorld::readState() {
  const Impl& w = *impl_;
  for (int i = 0; i < w.robot.dof(); ++i) {
    q_[i] = w.body->getJointPos(w.bullet_link[i]);
    qd_[i] = w.body->getJointVel(w.bullet_link[i]);
  }
}

void PhysicsWorld::updateContacts() {
  Impl& w = *impl_;
  std::fill(contacts_.begin(), contacts_.end(), false);
  const int manifolds = w.dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = w.dispatcher.getManifoldByIndexInternal(m);
    bool touching = false;
    for (int p = 0; p < manifold->getNumContacts() && !touching; ++p) {
      touching = manifold->getContactPoint(p).getDistance() < kTouchDistance;
    }
    if (!touching) continue;
    for (std::size_t o = 0; o < w.obstacles.size(); ++o) {
      if (manifold->getBody0() == w.obstacles[o].get() || manifold->getBody1() == w.obstacles[o].get()) {
        contacts_[o] = true;
      }
    }
  }
}

}  // namespace glissade
