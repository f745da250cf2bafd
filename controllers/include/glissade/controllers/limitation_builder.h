// Turns the robot's surroundings and its own limits into limitations at the end effector.
#pragma once

#include <vector>

#include "glissade/controllers/damped_inverse.h"
#include "glissade/controllers/geometry_distance.h"
#include "glissade/controllers/limitation.h"
#include "glissade/controllers/protection_zone.h"
#include "glissade/kinematics/kinematics.h"

namespace glissade {

// How far from a limitation the filters start to act.
enum class ActivationMode {
  kFixed,      // the fixed distances of LimitationOptions
  kAutomatic,  // from the control period and the speed limits: nothing passes in one tick
};

// The normal used for joint-limit and fixed-band singularity limitations.
enum class JointLimitNormal {
  kExact,   // the row of J^+ of the limited joint: exactly the commands that move the joint
            // into its limit are refused (eq. 1.8 applied to the joint; eq. 1.9 in 3-D)
  kThesis,  // eq. 3.1: J qd_away / |J qd_away|, the thesis's approximation
};

// Options of the limitation builder.
struct LimitationOptions {
  ArmGeometry geometry = ArmGeometry::kCapsules;
  ActivationMode activation = ActivationMode::kFixed;
  double activation_distance = 0.05;  // obstacles, fixed mode [m]
  double activation_angle = 0.05;     // joint limits and singularity bands, fixed mode [rad]
  double automatic_floor = 0.005;     // smallest automatic activation distance [m or rad]
  double automatic_factor = 2.0;      // periods of worst-case travel in automatic mode [-]
  double clearance = 0.0;             // distance kept from obstacles [m]
  double period = 0.002;              // control period [s]
  bool obstacles = true;
  bool joint_limits = true;
  bool singularities = true;          // the robot file's singularity bands
  bool zones = true;
  JointLimitNormal joint_limit_normal = JointLimitNormal::kExact;
  // The automatic singularity margin (thesis future work 1): a limitation on the decrease of
  // the Jacobian's smallest singular value once it falls below `sigma_activation` (its
  // gradient analytic, from the damped inverse's SVD: smallestSingularValueGradient).
  bool conditioning_limitation = false;
  double sigma_activation = 0.05;  // [m or -]
  double sigma_min = 0.02;         // the value treated as the limit itself [m or -]
};

// Builds the LimitationSet of one tick. Holds its scratch space; build() does not allocate.
class LimitationBuilder {
 public:
  LimitationBuilder(const RobotModel& robot, const LimitationOptions& options);

  // The distance within which obstacles must be queried (the largest activation distance),
  // the arm at rest.
  double cullDistance() const;
  // The same per piece of arm geometry (`geometry`'s capsules or points, in armCapsules()'s or
  // robot.points' order) at joint velocities qd, braking included: the braking travel of a
  // piece is bounded by its fastest point's speed, sum over the joints before it of |qd_j|
  // times the point's distance from joint j's origin. `out` must hold one entry per piece.
  void cullDistances(const KinematicsData& kinematics, const VectorQ& qd, ArmGeometry geometry,
                     std::vector<double>* out) const;

  // Fills `out` with every limitation within its activation distance. `qd` is the arm's joint
  // velocity now (measured); `J` and `inverse` are the end-effector Jacobian and its damped
  // inverse at `kinematics.q`; `distances` come from the distance source (GeometryDistance) for the
  // same configuration.
  //
  // A drive with acceleration limits does not stop at once: every activation distance grows by
  // the distance the arm may still travel into the limitation once the filter has stopped the
  // motion into it, its approach rate times stoppingTime(qd).
  void build(const KinematicsData& kinematics, const VectorQ& qd, const MatrixTQ& J,
             const DampedInverse& inverse, const std::vector<GeometryDistance>& distances,
             const std::vector<ProtectionZone>& zones, LimitationSet* out);

  // A bound on how long the distance to a limitation can keep shrinking once the filter has
  // turned the command away from it, from joint velocities qd [s]: the drive ramps all joints
  // together at the leading joint's acceleration limit (the drive model glissade's simulation uses), so the approach
  // rate falls at least as fast as from 1 to 0 in max_j (|qd_j| + qd_max_j) / qdd_max_j, and
  // even a command that changes every tick keeps the travel below rate x this time. 0 when
  // the joints have no acceleration limits.
  double stoppingTime(const VectorQ& qd) const;

  // Activation distance of a point with Jacobian J_WP in automatic mode [m].
  double automaticDistance(const Matrix6Q& J_WP) const;
  // Activation angle of joint i in automatic mode [rad].
  double automaticAngle(int joint) const;

  const LimitationOptions& options() const { return options_; }
  void setOptions(const LimitationOptions& options) { options_ = options; }

 private:
  // The activation distance grows by the travel while braking from approach rate `rate`.
  double braking(double rate) const { return rate > 0.0 ? rate * stopping_time_ : 0.0; }
  // The activation distance of a point with Jacobian J_WP, and of joint `joint`, before
  // braking: the fixed ones or the automatic ones, as the options say [m, rad].
  double pointActivation(const Matrix6Q& J_WP) const;
  double jointActivation(int joint) const;
  void addJointRow(int joint, double sign, double distance, double activation,
                   LimitationSource source, int index, const MatrixTQ& J,
                   const DampedInverse& inverse, LimitationSet* out) const;
  void addObstacles(const KinematicsData& kinematics, const DampedInverse& inverse,
                    const std::vector<GeometryDistance>& distances, LimitationSet* out) const;
  void addJointLimits(const KinematicsData& kinematics, const MatrixTQ& J,
                      const DampedInverse& inverse, LimitationSet* out) const;
  void addSingularities(const KinematicsData& kinematics, const MatrixTQ& J,
                        const DampedInverse& inverse, LimitationSet* out) const;
  void addConditioning(const KinematicsData& kinematics, const DampedInverse& inverse,
                       LimitationSet* out);
  void addZones(const KinematicsData& kinematics, const std::vector<ProtectionZone>& zones,
                LimitationSet* out) const;

  const RobotModel& robot_;
  LimitationOptions options_;
  double reach_ = 0.0;             // bound on any arm point's distance from the base [m]
  const VectorQ* qd_ = nullptr;    // the joint velocities of the tick being built
  double stopping_time_ = 0.0;     // stoppingTime(*qd_) [s]
};

// The signed distance of configuration `kinematics` to singularity k of `robot`, beyond its
// tolerance band: the nearest singular joint value [rad] or the point's distance to the axes'
// plane [m], minus the tolerance; < 0 inside the band.
double singularityDistance(const RobotModel& robot, const KinematicsData& kinematics, int k);

// The signed offset [m] of singularity s's point (kPointPlane) from the plane of the axes of
// joints s.joint and s.joint + 1, and that plane's unit normal; false if the axes are parallel.
bool singularityPlaneOffset(const KinematicsData& kinematics, const SingularityModel& s,
                            double* offset, Eigen::Vector3d* n_W);

// d offset / dq of singularityPlaneOffset's offset, given its normal n_W and the point p_W: the
// joints of the links after link s.joint move the point, and a coupled joint between joints
// s.joint and s.joint + 1 also turns the plane.
RowQ singularityPlaneGradient(const RobotModel& robot, const KinematicsData& kinematics,
                              const SingularityModel& s, const Eigen::Vector3d& n_W,
                              const Eigen::Vector3d& p_W);

// Smallest singular value of the end-effector Jacobian at q.
double smallestSingularValue(const RobotModel& robot, const VectorQ& q, KinematicsData* scratch);

// The gradient d sigma_min / dq at `kinematics.q` of the end-effector Jacobian's smallest
// singular value, from `inverse` (computed at the same q): u^T (dJ/dq_j) v with u, v its
// singular vectors, dJ/dq_j in closed form. A revolute joint j turns every column i >= j about
// its axis a_j (dJ_i = a_j x J_i, rows by rows: a slide's [d_i; 0] too), and moves the end
// effector for the columns before it (dJ_i = [a_i x Jv_j; 0], zero for a slide i). A prismatic
// joint j moves the end effector only: dJ_i = [a_i x d_j; 0] for the revolute columns before it,
// zero elsewhere. Both are the same sums with a slide's angular column zero. Exact where
// sigma_min is a simple singular value; no kinematics evaluated, no allocation.
RowQ smallestSingularValueGradient(const RobotModel& robot, const KinematicsData& kinematics,
                                   const DampedInverse& inverse);

}  // namespace glissade
