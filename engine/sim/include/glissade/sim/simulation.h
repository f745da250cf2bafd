// A scene run at its fixed control rate: command in, limitations, filter, joint velocities,
// physics step out. Deterministic.
#pragma once

#include <memory>
#include <vector>

#include "glissade/scene/scene.h"
#include "glissade/sim/teleop_controller.h"

namespace glissade {

class PhysicsWorld;

// How the arm follows the joint velocities.
enum class Dynamics {
  kMultiBody,  // a Bullet btMultiBody under gravity, velocity motors within the torque limits
  kKinematic,  // exact integration q += qd * period (for algorithm tests)
};

// Settings of a simulation beyond the scene.
struct SimulationOptions {
  FilterMode mode = FilterMode::kTrTr;
  Dynamics dynamics = Dynamics::kMultiBody;
  // physics steps per control period: one, the 2 ms of the thesis's 500 Hz tick (a UR5
  // e-series controller's period, and MuJoCo's default time step); the velocity servo is solved
  // implicitly with the contacts, so a longer step stays stable
  int substeps = 1;
  double contact_debounce = 0.1;  // a contact counts as a new onset after this long apart [s]
  VsdParameters vsd;         // spring-damper baseline parameters
};

// What one control tick did.
struct SimulationStep {
  double t = 0.0;          // time at the end of the tick [s]
  VectorQ q, qd;           // measured joint state after the tick [rad, rad/s]
  VectorT v_user;          // the command [m/s, rad/s]
  VectorT v_executed;      // end-effector velocity actually reached, J(q) qd
  FilterStatus status = FilterStatus::kFree;
  int active_limitations = 0;
  Eigen::Isometry3d X_W_E = Eigen::Isometry3d::Identity();
  double min_clearance = kNoDistance;            // signed, arm to every obstacle, capped at 0.25 m [m]
  double min_clearance_protected = kNoDistance;  // signed, to protected obstacles only, capped [m]
  bool in_contact = false;               // a link touches an obstacle (Bullet's pipeline)
  int contact_onsets = 0;                // new contacts with protected obstacles this tick
  int contact_onsets_unprotected = 0;    // new contacts with unprotected obstacles this tick
  int target = 0;                        // index of the current target (== size when done)
};

// Runs a scene. Owns its world, controller and physics.
class Simulation {
 public:
  Simulation(const Scene& scene, const SimulationOptions& options);
  ~Simulation();

  // One control tick with the user's command.
  const SimulationStep& step(const VectorT& v_user);

  const Scene& scene() const { return scene_; }
  const SimulationStep& last() const { return last_; }
  double time() const { return last_.t; }
  double period() const { return scene_.period(); }
  long ticks() const { return ticks_; }
  bool completed() const { return last_.target >= static_cast<int>(scene_.task.size()) && !scene_.task.empty(); }
  int targetsReached() const { return last_.target; }
  // Time at which the last target was reached [s] (negative if not yet).
  double completionTime() const { return completion_time_; }
  // Time each target was reached [s].
  const std::vector<double>& targetTimes() const { return target_times_; }
  int contacts() const { return contacts_; }
  int contactsUnprotected() const { return contacts_unprotected_; }
  double maxPenetration() const { return max_penetration_; }
  double minClearanceProtected() const { return min_clearance_protected_; }
  TeleopController& controller() { return *controller_; }
  const CollisionWorld& world() const { return *world_; }

 private:
  void measure();

  Scene scene_;
  SimulationOptions options_;
  std::unique_ptr<CollisionWorld> world_;
  std::unique_ptr<TeleopController> controller_;
  std::unique_ptr<PhysicsWorld> physics_;
  std::vector<double> last_contact_time_;  // per obstacle, -inf if never [s]
  SimulationStep last_;
  long ticks_ = 0;
  double completion_time_ = -1.0;
  std::vector<double> target_times_;
  int contacts_ = 0;
  int contacts_unprotected_ = 0;
  double max_penetration_ = 0.0;
  double min_clearance_protected_ = kNoDistance;
};

}  // namespace glissade
