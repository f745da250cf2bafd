#include "glissade/controllers/limitation_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

namespace glissade {
namespace {

// Angle difference wrapped into [-pi, pi].
double wrappedDifference(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

}  // namespace

double smallestSingularValue(const RobotModel& robot, const VectorQ& q, KinematicsData* scratch) {
  forwardKinematics(robot, q, scratch);
  MatrixTQ J;
  endEffectorJacobian(robot, *scratch, &J);
  Eigen::JacobiSVD<MatrixTQ> svd(J);
  return svd.singularValues()[svd.singularValues().size() - 1];
}

RowQ smallestSingularValueGradient(const RobotModel& robot, const KinematicsData& kinematics,
                                   const DampedInverse& inverse) {
  const int n = robot.dof();
  const bool twist = robot.task_space == TaskSpace::kTwist;
  Matrix6Q J6;  // the end effector's full Jacobian: the rotation rows are needed even for a
                // translation task
  const Eigen::Vector3d p_W_E = kinematics.X_W_E.translation();
  pointJacobian(robot, kinematics, kinematics.chain.back(), p_W_E, &J6);
  const VectorT& u = inverse.uMin();
  const VectorQ& v = inverse.vMin();
  // over the links of the chain c = 0, 1, ..., each with its joint's column J_c (of its own
  // coordinate, d theta / d q included) and the rate v_c of the coordinate it follows; with
  // w_c = sum_{b < c} v_b Jw_b and s_c = sum_{b >= c} v_b J_b:
  //   (dJ/dq_c) v = [a_c x s_c,lin + w_c x Jv_c ; a_c x s_c,ang],  a_c = Jw_c
  // which holds for slides as it stands: a prismatic joint's Jw_c is zero, so it adds nothing
  // to w, and its own derivative is [w_c x d_c; 0] with d_c = Jv_c its axis. A coordinate that
  // moves several links (a leader and its coupled joints) adds up their derivatives.
  Eigen::Matrix<double, 6, 1> suffix = J6 * v;  // s_0
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  RowQ g = RowQ::Zero(n);
  for (const int link : kinematics.chain) {
    const int j = linkCoordinate(robot, link);
    const Eigen::Matrix<double, 6, 1> column = linkJointColumn(robot, kinematics, link, p_W_E);
    const Eigen::Vector3d a = column.tail<3>();
    const Eigen::Vector3d Jv = column.head<3>();
    const Eigen::Vector3d d_lin = a.cross(suffix.head<3>()) + w.cross(Jv);
    double dsigma = u.head<3>().dot(d_lin);
    if (twist) dsigma += u.tail<3>().dot(a.cross(suffix.tail<3>()));
    g[j] += dsigma;
    suffix -= v[j] * column;
    w += v[j] * a;
  }
  return g;
}

LimitationBuilder::LimitationBuilder(const RobotModel& robot, const LimitationOptions& options)
    : robot_(robot), options_(options) {
  // a bound on the reach: every joint offset and every capsule end, added up
  for (int i = 0; i < robot.link_count(); ++i) {
    reach_ += linkJoint(robot, i).X_parent_joint.translation().norm();
    double link_extent = 0.0;
    for (const CapsuleModel& c : robot.links[i].capsules) {
      link_extent = std::max({link_extent, c.p_L_a.norm() + c.radius, c.p_L_b.norm() + c.radius});
    }
    reach_ += link_extent;
  }
  reach_ += robot.X_Ln_E.translation().norm();
}

double LimitationBuilder::automaticDistance(const Matrix6Q& J_WP) const {
  // worst-case travel of the point when every joint runs at its speed limit
  double speed = 0.0;
  for (int j = 0; j < robot_.dof(); ++j) {
    speed += J_WP.block<3, 1>(0, j).norm() * robot_.joints[j].qd_max;
  }
  return options_.automatic_floor + options_.automatic_factor * options_.period * speed;
}

double LimitationBuilder::automaticAngle(int joint) const {
  return options_.automatic_floor +
         options_.automatic_factor * options_.period * robot_.joints[joint].qd_max;
}

double LimitationBuilder::pointActivation(const Matrix6Q& J_WP) const {
  return options_.activation == ActivationMode::kFixed ? options_.activation_distance
                                                       : automaticDistance(J_WP);
}

double LimitationBuilder::jointActivation(int joint) const {
  return options_.activation == ActivationMode::kFixed ? options_.activation_angle
                                                       : automaticAngle(joint);
}

double LimitationBuilder::stoppingTime(const VectorQ& qd) const {
  double time = 0.0;
  for (int j = 0; j < robot_.dof(); ++j) {
    const JointModel& joint = robot_.joints[j];
    if (std::isfinite(joint.qdd_max)) {
      time = std::max(time, (std::abs(qd[j]) + joint.qd_max) / joint.qdd_max);
    }
  }
  return time;
}

double LimitationBuilder::cullDistance() const {
  // obstacles are measured out to the clearance plus the largest activation distance
  if (options_.activation == ActivationMode::kFixed) {
    return options_.clearance + options_.activation_distance;
  }
  double speed = 0.0;
  // a revolute joint moves a point at most its reach times its rate; a prismatic one at its rate
  for (int i = 0; i < robot_.link_count(); ++i) {
    const JointModel& j = linkJoint(robot_, i);
    const double rate = std::abs(j.sign) * robot_.joints[linkCoordinate(robot_, i)].qd_max;
    speed += (j.type == JointType::kPrismatic ? 1.0 : reach_) * rate;
  }
  return options_.clearance + options_.automatic_floor +
         options_.automatic_factor * options_.period * speed;
}

void LimitationBuilder::cullDistances(const KinematicsData& kinematics, const VectorQ& qd,
                                      ArmGeometry geometry, std::vector<double>* out) const {
  const double at_rest = cullDistance();
  const double stopping = stoppingTime(qd);
  // the fastest point of a ball (centre p_W, radius r) or of a capsule (the hull of two balls)
  // on link `link`: the revolute joint of each link j before it in the chain turns it about an
  // axis through X_W_L[j]'s origin, a prismatic one slides it, every point at the joint's rate
  auto speed = [&](int link, const Eigen::Vector3d& p_W_a, const Eigen::Vector3d& p_W_b, double r) {
    double v = 0.0;
    for (int c = 0; c <= kinematics.chain_position[link]; ++c) {
      const int j = kinematics.chain[c];
      const JointModel& joint = linkJoint(robot_, j);
      const double rate = std::abs(joint.sign * qd[linkCoordinate(robot_, j)]);
      if (joint.type == JointType::kPrismatic) {
        v += rate;
        continue;
      }
      const Eigen::Vector3d& o = kinematics.X_W_L[j].translation();
      v += rate * (std::max((p_W_a - o).norm(), (p_W_b - o).norm()) + r);
    }
    return v;
  };
  std::size_t g = 0;
  if (geometry == ArmGeometry::kCapsules) {
    for (int i = 0; i < robot_.link_count(); ++i) {
      for (const CapsuleModel& c : robot_.links[i].capsules) {
        const double v = stopping > 0.0 ? speed(i, kinematics.X_W_L[i] * c.p_L_a,
                                                kinematics.X_W_L[i] * c.p_L_b, c.radius)
                                        : 0.0;
        (*out)[g++] = at_rest + v * stopping;
      }
    }
  } else {
    for (const CollisionPointModel& s : robot_.points) {
      const Eigen::Vector3d p_W = kinematics.X_W_L[s.link] * s.p_L;
      const double v = stopping > 0.0 ? speed(s.link, p_W, p_W, s.radius) : 0.0;
      (*out)[g++] = at_rest + v * stopping;
    }
  }
}

void LimitationBuilder::addJointRow(int joint, double sign, double distance, double activation,
                                    LimitationSource source, int index, const MatrixTQ& J,
                                    const DampedInverse& inverse, LimitationSet* out) const {
  // the constraint sign * qd_joint >= 0, moved to the end effector
  Limitation l;
  l.distance = distance;
  l.activation_distance = activation;
  l.source = source;
  l.index = index;
  bool ok = false;
  if (options_.joint_limit_normal == JointLimitNormal::kThesis) {
    // eq. 3.1: the end-effector velocity of the joint moving away, normalised
    l.normal = sign * J.col(joint);
    const double norm = l.normal.norm();
    ok = norm > 1e-12;
    if (ok) l.normal /= norm;
  } else {
    RowQ g = RowQ::Zero(robot_.dof());
    g[joint] = sign;
    ok = inverse.transfer(g, &l.normal);
  }
  if (ok) out->add(l);
}

void LimitationBuilder::addObstacles(const KinematicsData& kinematics, const DampedInverse& inverse,
                                     const std::vector<GeometryDistance>& distances,
                                     LimitationSet* out) const {
  Matrix6Q J_WP;
  for (const GeometryDistance& d : distances) {
    pointJacobian(robot_, kinematics, d.link, d.p_W_arm, &J_WP);
    // g = n^T J_p: the rate at which the distance grows; eq. 1.8 / 3.11 moves it to the EE
    const RowQ g = d.n_W.transpose() * J_WP.topRows<3>();
    const double activation = pointActivation(J_WP) + braking(-g.dot(*qd_));
    const double distance = d.distance - options_.clearance;
    if (distance >= activation) continue;
    Limitation l;
    l.distance = distance;
    l.activation_distance = activation;
    l.source = LimitationSource::kObstacle;
    l.index = d.geometry;
    l.other = d.obstacle;
    // a moving obstacle: the distance must not shrink, g qd >= n . v_obstacle, which at the end
    // effector reads normal . v >= n . v_obstacle / |g J^+|
    double scale = 0.0;
    if (!inverse.transfer(g, &l.normal, &scale)) continue;
    l.rate = d.n_W.dot(d.v_W_obstacle) / scale;
    out->add(l);
  }
}

void LimitationBuilder::addJointLimits(const KinematicsData& kinematics, const MatrixTQ& J,
                                       const DampedInverse& inverse, LimitationSet* out) const {
  for (int i = 0; i < robot_.dof(); ++i) {
    const JointModel& joint = robot_.joints[i];
    if (joint.continuous) continue;
    // a prismatic joint's limits are in metres: in fixed mode, the obstacles' distance
    const double activation =
        joint.type == JointType::kPrismatic && options_.activation == ActivationMode::kFixed
            ? options_.activation_distance
            : jointActivation(i);
    const double q = kinematics.q[i];
    const double qd = (*qd_)[i];
    const double to_upper = joint.q_max - q;
    const double to_lower = q - joint.q_min;
    const double upper_activation = activation + braking(qd);
    const double lower_activation = activation + braking(-qd);
    if (to_upper < upper_activation) {
      addJointRow(i, -1.0, to_upper, upper_activation, LimitationSource::kJointLimit, i, J,
                  inverse, out);
    }
    if (to_lower < lower_activation) {
      addJointRow(i, +1.0, to_lower, lower_activation, LimitationSource::kJointLimit, i, J,
                  inverse, out);
    }
  }
}

bool singularityPlaneOffset(const KinematicsData& kinematics, const SingularityModel& s,
                            double* offset, Eigen::Vector3d* n_W) {
  const int a = s.joint;
  const Eigen::Vector3d z_a = kinematics.X_W_L[a].linear().col(2);
  const Eigen::Vector3d z_b = kinematics.X_W_L[a + 1].linear().col(2);
  *n_W = z_a.cross(z_b);
  if (n_W->norm() < 1e-9) return false;
  n_W->normalize();
  const Eigen::Vector3d p_W = kinematics.X_W_L[s.link] * s.p_L;
  *offset = n_W->dot(p_W - kinematics.X_W_L[a].translation());
  return true;
}

RowQ singularityPlaneGradient(const RobotModel& robot, const KinematicsData& kinematics,
                              const SingularityModel& s, const Eigen::Vector3d& n_W,
                              const Eigen::Vector3d& p_W) {
  // d offset / dq for offset = n . (p - o_a), n = unit(z_a x z_b): over the joints of the links
  // of the chain after link a, up to the point's (the plane and the point move rigidly with
  // link a and what carries it). Each moves the point; a coupled joint between joints a and
  // a + 1 also turns the axis z_b, and with it the plane.
  const int a = s.joint;
  const Eigen::Vector3d& o_a = kinematics.X_W_L[a].translation();
  const Eigen::Vector3d z_a = kinematics.X_W_L[a].linear().col(2);
  const Eigen::Vector3d z_b = kinematics.X_W_L[a + 1].linear().col(2);
  const double cross = z_a.cross(z_b).norm();
  RowQ g = RowQ::Zero(robot.dof());
  const int from = kinematics.chain_position[a] + 1;
  const int b = kinematics.chain_position[a + 1];
  for (int c = from; c <= kinematics.chain_position[s.link]; ++c) {
    const int link = kinematics.chain[c];
    const JointModel& joint = linkJoint(robot, link);
    // the point's motion
    double d = n_W.dot(linkJointColumn(robot, kinematics, link, p_W).head<3>());
    if (c < b && joint.type == JointType::kRevolute) {
      // and the plane's, z_b turning about z_c
      const Eigen::Vector3d z_c = kinematics.X_W_L[link].linear().col(2);
      const Eigen::Vector3d dn = z_a.cross(z_c.cross(z_b)) / cross;
      d += joint.sign * (dn - n_W.dot(dn) * n_W).dot(p_W - o_a);
    }
    g[linkCoordinate(robot, link)] += d;
  }
  return g;
}

double singularityDistance(const RobotModel& robot, const KinematicsData& kinematics, int k) {
  const SingularityModel& s = robot.singularities[k];
  if (s.kind == SingularityModel::Kind::kJointValue) {
    double nearest = std::numeric_limits<double>::infinity();
    for (double value : s.values) {
      nearest = std::min(nearest, std::abs(wrappedDifference(kinematics.q[s.joint], value)));
    }
    return nearest - s.tolerance;
  }
  double offset = 0.0;
  Eigen::Vector3d n_W;
  if (!singularityPlaneOffset(kinematics, s, &offset, &n_W)) return -s.tolerance;
  return std::abs(offset) - s.tolerance;
}

void LimitationBuilder::addSingularities(const KinematicsData& kinematics, const MatrixTQ& J,
                                         const DampedInverse& inverse, LimitationSet* out) const {
  Matrix6Q J_WP;
  for (int k = 0; k < static_cast<int>(robot_.singularities.size()); ++k) {
    const SingularityModel& s = robot_.singularities[k];
    if (s.kind == SingularityModel::Kind::kJointValue) {
      const double band = jointActivation(s.joint);
      for (double value : s.values) {
        // eq. 3.2-3.4: keep the joint out of the band around the singular value
        const double offset = wrappedDifference(kinematics.q[s.joint], value);
        const double distance = std::abs(offset) - s.tolerance;
        const double away = offset >= 0.0 ? 1.0 : -1.0;
        const double activation = band + braking(-away * (*qd_)[s.joint]);
        if (distance >= activation) continue;
        addJointRow(s.joint, away, distance, activation, LimitationSource::kSingularity, k, J,
                    inverse, out);
      }
      continue;
    }
    // the point's signed distance to the plane of the axes of joints s.joint and s.joint + 1
    Eigen::Vector3d n_W;
    double offset = 0.0;
    if (!singularityPlaneOffset(kinematics, s, &offset, &n_W)) continue;
    const Eigen::Vector3d p_W = kinematics.X_W_L[s.link] * s.p_L;
    pointJacobian(robot_, kinematics, s.link, p_W, &J_WP);
    const RowQ g = (offset >= 0.0 ? 1.0 : -1.0) * singularityPlaneGradient(robot_, kinematics, s, n_W, p_W);
    const double activation = pointActivation(J_WP) + braking(-g.dot(*qd_));
    const double distance = std::abs(offset) - s.tolerance;
    if (distance >= activation) continue;
    Limitation l;
    l.distance = distance;
    l.activation_distance = activation;
    l.source = LimitationSource::kSingularity;
    l.index = k;
    if (inverse.transfer(g, &l.normal)) out->add(l);
  }
}

void LimitationBuilder::addConditioning(const KinematicsData& kinematics,
                                        const DampedInverse& inverse, LimitationSet* out) {
  const double sigma = inverse.sigmaMin();
  const double distance = sigma - options_.sigma_min;
  const double activation = options_.sigma_activation - options_.sigma_min;
  if (distance >= activation) return;
  const RowQ g = smallestSingularValueGradient(robot_, kinematics, inverse);
  Limitation l;
  l.distance = distance;
  l.activation_distance = activation;
  l.source = LimitationSource::kSingularity;
  l.index = static_cast<int>(robot_.singularities.size());  // past the file's singularities
  if (inverse.transfer(g, &l.normal)) out->add(l);
}

void LimitationBuilder::addZones(const KinematicsData& kinematics,
                                 const std::vector<ProtectionZone>& zones,
                                 LimitationSet* out) const {
  const int dim = robot_.task_dim();
  const Eigen::Vector3d p_W_E = kinematics.X_W_E.translation();
  for (int z = 0; z < static_cast<int>(zones.size()); ++z) {
    if (!zones[z].contains(p_W_E)) continue;
    for (const Vector6d& n : zones[z].normals) {
      Limitation l;
      l.normal = n.head(dim);
      const double norm = l.normal.norm();
      if (norm < 1e-12) continue;
      l.normal /= norm;
      l.distance = 0.0;
      l.activation_distance = options_.activation_distance;
      l.source = LimitationSource::kZone;
      l.index = z;
      out->add(l);
    }
  }
}

void LimitationBuilder::build(const KinematicsData& kinematics, const VectorQ& qd,
                              const MatrixTQ& J, const DampedInverse& inverse,
                              const std::vector<GeometryDistance>& distances,
                              const std::vector<ProtectionZone>& zones, LimitationSet* out) {
  out->clear();
  qd_ = &qd;
  stopping_time_ = stoppingTime(qd);
  if (options_.obstacles) addObstacles(kinematics, inverse, distances, out);
  if (options_.joint_limits) addJointLimits(kinematics, J, inverse, out);
  if (options_.singularities) addSingularities(kinematics, J, inverse, out);
  if (options_.conditioning_limitation) addConditioning(kinematics, inverse, out);
  if (options_.zones) addZones(kinematics, zones, out);
}

}  // namespace glissade
