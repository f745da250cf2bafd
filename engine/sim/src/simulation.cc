#include "glissade/sim/simulation.h"

#include "glissade/sim/physics_world.h"

namespace glissade {
namespace {

// Clearance is measured up to this distance; farther reads as this value [m]. (Nothing within
// reach of a limitation is farther; the cap keeps far obstacles cheap.)
constexpr double kClearanceHorizon = 0.25;

TeleopConfig teleopConfig(const Scene& scene, const SimulationOptions& options) {
  TeleopConfig config;
  config.mode = options.mode;
  config.period = scene.period();
  config.limitations = scene.limitations;
  config.limitations.period = scene.period();
  config.filter.vsd = options.vsd;
  return config;
}

}  // namespace

Simulation::Simulation(const Scene& scene, const SimulationOptions& options)
    : scene_(scene), options_(options) {
  world_ = std::make_unique<CollisionWorld>(scene_.robot, scene_.obstacles);
  controller_ = std::make_unique<TeleopController>(scene_.robot, world_.get(), scene_.zones,
                                                   teleopConfig(scene_, options_));
  physics_ = std::make_unique<PhysicsWorld>(scene_.robot, scene_.obstacles, scene_.period(),
                                            options_.substeps);
  const int n = scene_.robot.dof();
  physics_->setState(scene_.q_start, VectorQ::Zero(n));
  last_contact_time_.assign(scene_.obstacles.size(), -1e18);
  for (std::size_t o = 0; o < scene_.obstacles.size(); ++o) {
    if (physics_->contacts()[o]) last_contact_time_[o] = 0.0;  // touching from the start
  }
  physics_->excuseOverlaps();
  last_.q = scene_.q_start;
  last_.qd = VectorQ::Zero(n);
  last_.v_user = VectorT::Zero(scene_.robot.task_dim());
  last_.v_executed = last_.v_user;
  measure();
}

Simulation::~Simulation() = default;

void Simulation::measure() {
  // the controller's kinematics, which its next tick (at this q) uses as they are
  const KinematicsData& kinematics = controller_->kinematicsAt(last_.q);
  last_.X_W_E = kinematics.X_W_E;
  world_->setArmPose(kinematics);
  const CollisionWorld::Clearance clearance = world_->clearance(ArmGeometry::kCapsules, kClearanceHorizon);
  last_.min_clearance = clearance.any;
  last_.min_clearance_protected = clearance.protected_only;
  min_clearance_protected_ = std::min(min_clearance_protected_, last_.min_clearance_protected);
  max_penetration_ = std::max(max_penetration_, -last_.min_clearance_protected);
  // task progress: targets in order
  while (last_.target < static_cast<int>(scene_.task.size()) &&
         scene_.task[last_.target].reachedBy(last_.X_W_E)) {
    target_times_.push_back(last_.t);
    ++last_.target;
    if (last_.target == static_cast<int>(scene_.task.size())) completion_time_ = last_.t;
  }
}

const SimulationStep& Simulation::step(const VectorT& v_user) {
  const double dt = scene_.period();
  // scripted obstacles move to where they are at the start of the tick
  for (const ObstaclePath& path : scene_.paths) {
    const Eigen::Isometry3d X = path.poseAt(last_.t);
    world_->setObstaclePose(path.obstacle, X);
    world_->setObstacleVelocity(path.obstacle, path.velocityAt(last_.t), path.angularVelocityAt(last_.t));
    physics_->setObstaclePose(path.obstacle, X);
  }
  // the control tick on the measured state
  const TickResult& tick = controller_->tick(last_.q, last_.qd, v_user);
  last_.v_user = v_user;
  last_.status = tick.filter.status;
  last_.active_limitations = tick.filter.active_count;
  // the arm follows
  if (options_.dynamics == Dynamics::kKinematic) {
    physics_->setState(last_.q + tick.qd * dt, tick.qd);
  } else {
    physics_->step(tick.qd);
  }
  last_.q = physics_->q();
  last_.qd = physics_->qd();
  last_.t = (++ticks_) * dt;
  // contacts from Bullet's own pipeline: an onset (after `contact_debounce` apart, so that a
  // chattering contact counts once) is a collision
  last_.in_contact = false;
  last_.contact_onsets = 0;
  last_.contact_onsets_unprotected = 0;
  const std::vector<bool>& now = physics_->contacts();
  for (std::size_t o = 0; o < now.size(); ++o) {
    if (!now[o]) continue;
    last_.in_contact = true;
    if (last_.t - last_contact_time_[o] > options_.contact_debounce + 0.5 * dt) {
      if (scene_.obstacles[o].is_protected) {
        ++last_.contact_onsets;
      } else {
        ++last_.contact_onsets_unprotected;
      }
    }
    last_contact_time_[o] = last_.t;
  }
  contacts_ += last_.contact_onsets;
  contacts_unprotected_ += last_.contact_onsets_unprotected;
  measure();
  // executed end-effector velocity at the new state (the Jacobian is the next tick's)
  last_.v_executed = controller_->jacobianAt(last_.q) * last_.qd;
  return last_;
}

}  // namespace glissade
