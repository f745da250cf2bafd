// CollisionWorld: the signed distances between the arm geometry (link capsules, collision
// points) and every obstacle shape, checked against closed forms written here independently of
// Bullet (distance, witness points and normal to 1e-6), over hand-picked cases and seeded random
// sweeps; and the culling, protection filter and moving obstacles of queryDistances.
// One suite named after the file, so that `ctest -R collision_world` selects these tests.
#include "glissade/geometry/collision_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/box_corners.h"
#include "glissade/kinematics/kinematics.h"

namespace glissade {
namespace {

using glissade::testing::boxCorners;

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kTol = 1e-6;     // on distances and witness points [m] and on normals [-]
constexpr double kUnique = 1e-4;  // a nearest feature this much nearer than the next is unique [m]
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string str(const Vector3d& v) {
  std::ostringstream s;
  s.precision(12);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Closed forms, independent of Bullet. All in the obstacle's own frame.

// Signed distance of a point to a convex shape, with the nearest boundary point q and the
// outward normal n there. `ambiguity`: how much farther the next nearest feature is (the normal
// and q are unique when it is clearly positive); infinite outside, where q is always unique.
struct PointSd {
  double sd = 0;
  Vector3d q = Vector3d::Zero();
  Vector3d n = Vector3d::UnitZ();
  double ambiguity = kInf;
};

// Box [-h, h]: clamping outside; inside, the nearest face.
PointSd pointBox(const Vector3d& p, const Vector3d& h) {
  PointSd r;
  const Vector3d q = p.cwiseMax(-h).cwiseMin(h);
  const Vector3d d = p - q;
  if (d.norm() > 0) {
    r.sd = d.norm();
    r.q = q;
    r.n = d / r.sd;
    return r;
  }
  const Vector3d face = h - p.cwiseAbs();
  int k = 0;
  face.minCoeff(&k);
  double second = kInf;
  for (int i = 0; i < 3; ++i) {
    if (i != k) second = std::min(second, face[i]);
  }
  const double s = p[k] >= 0 ? 1.0 : -1.0;
  r.sd = -face[k];
  r.q = p;
  r.q[k] = s * h[k];
  r.n = s * Vector3d::Unit(k);
  r.ambiguity = std::min(second - face[k], 2 * std::abs(p[k]));  // next face, or the opposite one
  return r;
}

// Cylinder of radius R about z, z in [-H, H].
PointSd pointCylinder(const Vector3d& p, double R, double H) {
  PointSd r;
  const double rho = std::hypot(p.x(), p.y());
  const Vector3d u = rho > 0 ? Vector3d(p.x() / rho, p.y() / rho, 0) : Vector3d::UnitX();
  if (rho > R || std::abs(p.z()) > H) {
    r.q = std::min(rho, R) * u;
    r.q.z() = std::clamp(p.z(), -H, H);
    r.sd = (p - r.q).norm();
    r.n = (p - r.q) / r.sd;
    return r;
  }
  const double dr = R - rho;
  const double dz = H - std::abs(p.z());
  if (dr < dz) {
    r.sd = -dr;
    r.q = p + dr * u;
    r.n = u;
    r.ambiguity = std::min(dz - dr, rho);  // at the axis every radial direction is nearest
  } else {
    const double s = p.z() >= 0 ? 1.0 : -1.0;
    r.sd = -dz;
    r.q = p;
    r.q.z() = s * H;
    r.n = s * Vector3d::UnitZ();
    r.ambiguity = std::min(dr - dz, 2 * std::abs(p.z()));
  }
  return r;
}

// Sphere of radius R at the origin.
PointSd pointSphere(const Vector3d& p, double R) {
  PointSd r;
  const double rho = p.norm();
  r.n = rho > 0 ? Vector3d(p / rho) : Vector3d::UnitZ();
  r.sd = rho - R;
  r.q = R * r.n;
  r.ambiguity = rho;
  return r;
}

Vector3d closestOnSegment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vector3d closestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                           const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// A convex polytope given by its triangles (any orientation; made outward here).
struct Polytope {
  std::vector<Vector3d> vertices;
  std::vector<std::array<Vector3d, 3>> triangles;
  std::vector<Vector3d> normals;  // outward
  std::vector<double> offsets;    // plane: n.x = offset
};

Polytope makePolytope(const std::vector<Vector3d>& vertices,
                      const std::vector<std::array<int, 3>>& faces) {
  Polytope P;
  P.vertices = vertices;
  Vector3d centroid = Vector3d::Zero();
  for (const Vector3d& v : vertices) centroid += v / vertices.size();
  for (const auto& f : faces) {
    const std::array<Vector3d, 3> t{vertices[f[0]], vertices[f[1]], vertices[f[2]]};
    Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    if (n.dot(t[0] - centroid) < 0) n = -n;
    P.triangles.push_back(t);
    P.normals.push_back(n);
    P.offsets.push_back(n.dot(t[0]));
  }
  return P;
}

// Outside: the nearest point over all triangles; inside: the nearest face plane.
PointSd pointPolytope(const Vector3d& p, const Polytope& P) {
  PointSd r;
  double max_plane = -kInf;
  for (std::size_t i = 0; i < P.normals.size(); ++i) {
    max_plane = std::max(max_plane, P.normals[i].dot(p) - P.offsets[i]);
  }
  if (max_plane > 0) {
    double best = kInf;
    for (const auto& t : P.triangles) {
      const Vector3d q = closestOnTriangle(p, t[0], t[1], t[2]);
      if ((p - q).norm() < best) {
        best = (p - q).norm();
        r.q = q;
      }
    }
    r.sd = best;
    r.n = (p - r.q) / best;
    return r;
  }
  double best = kInf, second = kInf;
  for (std::size_t i = 0; i < P.normals.size(); ++i) {
    const double depth = P.offsets[i] - P.normals[i].dot(p);
    if (depth < best) {
      second = best;
      best = depth;
      r.n = P.normals[i];
    } else {
      second = std::min(second, depth);
    }
  }
  r.sd = -best;
  r.q = p + best * r.n;
  r.ambiguity = second - best;
  return r;
}

// Closest points of segments p1q1 and p2q2: the interior stationary pair if it is valid, else
// the best pair with an end of either segment (which covers parallel segments).
struct SegSeg {
  Vector3d c1, c2;
  double dist = kInf;
};

SegSeg closestSegSeg(const Vector3d& p1, const Vector3d& q1, const Vector3d& p2,
                     const Vector3d& q2) {
  SegSeg best;
  auto consider = [&](const Vector3d& c1, const Vector3d& c2) {
    const double d = (c1 - c2).norm();
    if (d < best.dist) best = {c1, c2, d};
  };
  const Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), b = d1.dot(d2);
  const double c = d1.dot(r), f = d2.dot(r);
  const double denom = a * e - b * b;
  if (denom > 1e-14 * a * e) {
    const double s = (b * f - c * e) / denom;
    const double t = (a * f - b * c) / denom;
    if (s >= 0 && s <= 1 && t >= 0 && t <= 1) consider(p1 + s * d1, p2 + t * d2);
  }
  consider(p1, closestOnSegment(p1, p2, q2));
  consider(q1, closestOnSegment(q1, p2, q2));
  consider(closestOnSegment(p2, p1, q1), p2);
  consider(closestOnSegment(q2, p1, q1), q2);
  return best;
}

// The signed distance between the core of an arm piece (a point or a segment, without its
// radius) and a whole obstacle, as the arm's result would be before subtracting the arm radius.
struct CoreSd {
  double sd = 0;
  Vector3d p_core = Vector3d::Zero();  // nearest point of the arm core
  Vector3d q = Vector3d::Zero();       // witness on the obstacle
  Vector3d n = Vector3d::UnitZ();      // from the obstacle to the arm
  double ambiguity = kInf;             // of the normal, as in PointSd
  bool witness_unique = true;
  Vector3d normal_axis = Vector3d::Zero();  // nonzero: the normal is +-this (crossing segments)
};

CoreSd fromPoint(const Vector3d& p, const PointSd& s) {
  CoreSd c;
  c.sd = s.sd;
  c.p_core = p;
  c.q = s.q;
  c.n = s.n;
  c.ambiguity = s.ambiguity;
  return c;
}

// A segment against the box [-h, h].
CoreSd segmentBox(const Vector3d& a, const Vector3d& b, const Vector3d& h) {
  const Vector3d s = b - a;
  // Overlap: the Minkowski difference (segment - box) is a zonotope whose facet normals are the
  // cross products of its generators (the box axes and the segment): the depth is the least
  // support value over them.
  std::vector<Vector3d> normals = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()};
  for (int k = 0; k < 3; ++k) {
    const Vector3d c = Vector3d::Unit(k).cross(s);
    if (c.norm() <= 1e-9 * s.norm()) continue;
    const Vector3d m = c.normalized();
    bool duplicate = false;
    for (const Vector3d& other : normals) duplicate |= std::abs(other.dot(m)) > 1 - 1e-12;
    if (!duplicate) normals.push_back(m);
  }
  double best = kInf, second = kInf;
  Vector3d m_best = Vector3d::UnitZ();
  for (const Vector3d& m0 : normals) {
    for (double sign : {1.0, -1.0}) {
      const Vector3d m = sign * m0;
      const double support = std::max(m.dot(a), m.dot(b)) + m.cwiseAbs().dot(h);
      if (support < best) {
        second = best;
        best = support;
        m_best = m;
      } else {
        second = std::min(second, support);
      }
    }
  }
  CoreSd c;
  if (best > 0) {
    c.sd = -best;
    c.n = -m_best;  // the arm leaves the box along -m
    c.p_core = m_best.dot(a) >= m_best.dot(b) ? a : b;
    c.q = c.p_core + best * c.n;
    c.ambiguity = second - best;
    c.witness_unique = false;  // face contacts: any point of the overlap
    return c;
  }
  // Apart: the nearest pair involves an end of the segment or an edge of the box.
  double dist = kInf;
  auto consider = [&](const Vector3d& p_arm, const Vector3d& p_box) {
    const double d = (p_arm - p_box).norm();
    if (d < dist) {
      dist = d;
      c.p_core = p_arm;
      c.q = p_box;
    }
  };
  for (const Vector3d& end : {a, b}) consider(end, pointBox(end, h).q);
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (double si : {-1.0, 1.0}) {
      for (double sj : {-1.0, 1.0}) {
        Vector3d e0 = Vector3d::Zero();
        e0[i] = si * h[i];
        e0[j] = sj * h[j];
        Vector3d e1 = e0;
        e0[k] = -h[k];
        e1[k] = h[k];
        const SegSeg ss = closestSegSeg(a, b, e0, e1);
        consider(ss.c1, ss.c2);
      }
    }
  }
  c.sd = dist;
  c.n = (c.p_core - c.q) / dist;
  // a segment (nearly) parallel to a face or an edge touches along a stretch
  c.witness_unique = s.cwiseAbs().minCoeff() > 1e-3 * s.norm();
  return c;
}

// A segment (or point: a == b) against a capsule obstacle about z, z in [-H, H], radius R.
CoreSd segmentCapsule(const Vector3d& a, const Vector3d& b, double R, double H) {
  const Vector3d A(0, 0, -H), B(0, 0, H);
  const SegSeg ss = closestSegSeg(a, b, A, B);
  CoreSd c;
  c.p_core = ss.c1;
  if (ss.dist > 1e-12) {
    c.n = (ss.c1 - ss.c2) / ss.dist;
    c.sd = ss.dist - R;
    const Vector3d s = b - a;
    c.witness_unique = s.norm() == 0 || std::abs(s.normalized().z()) < 1 - 1e-6;
  } else {  // the axes cross: the overlap is a flat parallelogram grown by the radii
    c.sd = -R;
    c.normal_axis = (b - a).cross(B - A).normalized();
    c.n = c.normal_axis;
    c.witness_unique = false;
  }
  c.q = ss.c2 + R * c.n;
  return c;
}

// ---------------------------------------------------------------------------------------------
// The expected result and how far the world's result is from it.

struct Expected {
  double distance = 0;
  Vector3d n = Vector3d::UnitZ();
  Vector3d p_arm = Vector3d::Zero();
  Vector3d p_obstacle = Vector3d::Zero();
  bool normal_unique = true;
  bool witness_unique = true;
  Vector3d normal_axis = Vector3d::Zero();
};

// From a core result in the obstacle frame, for an arm piece of radius r.
Expected fromCore(const CoreSd& c, double r, const Isometry3d& X_W_O) {
  Expected e;
  e.distance = c.sd - r;
  e.n = X_W_O.linear() * c.n;
  e.p_obstacle = X_W_O * c.q;
  e.p_arm = e.p_obstacle + e.distance * e.n;
  e.normal_unique = c.ambiguity > kUnique && c.normal_axis.isZero();
  e.witness_unique = c.witness_unique && e.normal_unique;
  e.normal_axis = X_W_O.linear() * c.normal_axis;
  return e;
}

struct Errors {
  static constexpr int kCount = 6;
  static constexpr std::array<const char*, kCount> kNames = {
      "distance", "normal", "witness", "p_arm - p_obstacle - distance * n", "off surface",
      "|n| - 1"};
  std::array<double, kCount> e{};
};

using SurfaceSd = std::function<double(const Vector3d& p_W)>;

// obstacle_sd / arm_sd: signed distance of a world point to the obstacle / the arm piece; the
// witness points must lie on both surfaces whether or not they are unique.
Errors compare(const GeometryDistance& g, const Expected& x, const SurfaceSd& obstacle_sd,
               const SurfaceSd& arm_sd) {
  Errors r;
  r.e[0] = std::abs(g.distance - x.distance);
  if (!x.normal_axis.isZero()) {
    const double sign = g.n_W.dot(x.normal_axis) >= 0 ? 1.0 : -1.0;
    r.e[1] = (g.n_W - sign * x.normal_axis).norm();
  } else if (x.normal_unique) {
    r.e[1] = (g.n_W - x.n).norm();
  }
  if (x.witness_unique) {
    r.e[2] = std::max((g.p_W_arm - x.p_arm).norm(), (g.p_W_obstacle - x.p_obstacle).norm());
  }
  r.e[3] = (g.p_W_arm - g.p_W_obstacle - g.distance * g.n_W).norm();
  r.e[4] = std::max(std::abs(obstacle_sd(g.p_W_obstacle)), std::abs(arm_sd(g.p_W_arm)));
  r.e[5] = std::abs(g.n_W.norm() - 1);
  return r;
}

std::string describe(const GeometryDistance& g, const Expected& x) {
  std::ostringstream s;
  s.precision(12);
  s << "got d=" << g.distance << " n=" << str(g.n_W) << " p_arm=" << str(g.p_W_arm)
    << " p_obs=" << str(g.p_W_obstacle) << "; expected d=" << x.distance << " n=" << str(x.n)
    << (x.normal_unique ? "" : " (not unique)") << " p_arm=" << str(x.p_arm)
    << " p_obs=" << str(x.p_obstacle) << (x.witness_unique ? "" : " (not unique)");
  return s.str();
}

// The worst error of each kind over a sweep, with the case that produced it.
class Sweep {
 public:
  explicit Sweep(std::string name) : name_(std::move(name)) {}

  void add(const Errors& err, const std::function<std::string()>& what) {
    ++count_;
    for (int i = 0; i < Errors::kCount; ++i) {
      if (err.e[i] > worst_[i]) {
        worst_[i] = err.e[i];
        if (err.e[i] > kTol) worst_case_[i] = what();
      }
    }
  }
  void expectWithin(double tol) const {
    for (int i = 0; i < Errors::kCount; ++i) {
      EXPECT_LE(worst_[i], tol) << name_ << ": worst " << Errors::kNames[i] << " error over "
                                << count_ << " cases, in: " << worst_case_[i];
    }
  }
  int count() const { return count_; }

 private:
  std::string name_;
  int count_ = 0;
  std::array<double, Errors::kCount> worst_{};
  std::array<std::string, Errors::kCount> worst_case_;
};

// ---------------------------------------------------------------------------------------------
// Tiny robots and scenes.

JointModel revoluteJoint(const std::string& name) {
  JointModel j;
  j.name = name;
  j.q_min = -std::numbers::pi;
  j.q_max = std::numbers::pi;
  j.qd_max = 1.0;
  j.torque_max = 10.0;
  return j;
}

// One revolute joint; its link carries `capsules` and the collision points `points`.
RobotModel oneLinkRobot(std::vector<CapsuleModel> capsules,
                        std::vector<CollisionPointModel> points = {}) {
  RobotModel robot;
  robot.name = "one_link";
  robot.joints.push_back(revoluteJoint("j0"));
  LinkModel link;
  link.name = "l0";
  link.mass = 1.0;
  link.capsules = std::move(capsules);
  robot.links.push_back(link);
  robot.points = std::move(points);
  return robot;
}

// The arm piece: a capsule a-b of radius r in the link frame, as a link capsule (kCapsules)
// or, when a == b, as a collision point (kPoints).
RobotModel pieceRobot(const Vector3d& a, const Vector3d& b, double r, ArmGeometry g) {
  if (g == ArmGeometry::kPoints) return oneLinkRobot({}, {{0, a, r}});
  return oneLinkRobot({{a, b, r}});
}

VectorQ jointValues(std::initializer_list<double> values) {
  VectorQ q(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

// Runs the forward kinematics of `robot` at q and places the arm; returns the link poses.
std::vector<Isometry3d> poseArm(const RobotModel& robot, const VectorQ& q, CollisionWorld* world) {
  KinematicsData data(robot);
  forwardKinematics(robot, q, &data);
  world->setArmPose(data);
  return data.X_W_L;
}

Isometry3d pose(const Vector3d& t, double angle, const Vector3d& axis) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = t;
  return X;
}

ObstacleModel boxObstacle(const Vector3d& h, const Isometry3d& X = Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "box";
  o.shape = ObstacleShape::kBox;
  o.half_extents = h;
  o.X_W_O = X;
  return o;
}
ObstacleModel sphereObstacle(double R, const Isometry3d& X = Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "sphere";
  o.shape = ObstacleShape::kSphere;
  o.radius = R;
  o.X_W_O = X;
  return o;
}
ObstacleModel cylinderObstacle(double R, double L, const Isometry3d& X = Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "cylinder";
  o.shape = ObstacleShape::kCylinder;
  o.radius = R;
  o.length = L;
  o.X_W_O = X;
  return o;
}
ObstacleModel capsuleObstacle(double R, double L, const Isometry3d& X = Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "capsule";
  o.shape = ObstacleShape::kCapsule;
  o.radius = R;
  o.length = L;
  o.X_W_O = X;
  return o;
}
ObstacleModel hullObstacle(std::vector<Vector3d> points, double margin = 0,
                           const Isometry3d& X = Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "hull";
  o.shape = ObstacleShape::kHull;
  o.points = std::move(points);
  o.margin = margin;
  o.X_W_O = X;
  return o;
}

// The signed distance of a point in the obstacle frame to each obstacle kind (margin included).
std::function<double(const Vector3d&)> obstacleSdInFrame(const ObstacleModel& o,
                                                         const Polytope* hull = nullptr) {
  switch (o.shape) {
    case ObstacleShape::kBox:
      return [h = o.half_extents](const Vector3d& p) { return pointBox(p, h).sd; };
    case ObstacleShape::kSphere:
      return [R = o.radius](const Vector3d& p) { return p.norm() - R; };
    case ObstacleShape::kCylinder:
      return [R = o.radius, H = 0.5 * o.length](const Vector3d& p) {
        return pointCylinder(p, R, H).sd;
      };
    case ObstacleShape::kCapsule:
      return [R = o.radius, H = 0.5 * o.length](const Vector3d& p) {
        return (p - closestOnSegment(p, Vector3d(0, 0, -H), Vector3d(0, 0, H))).norm() - R;
      };
    case ObstacleShape::kHull:
      return [P = *hull, m = o.margin](const Vector3d& p) { return pointPolytope(p, P).sd - m; };
  }
  return nullptr;
}

// A scene of one arm piece and one obstacle, for a hand-picked case: the link frame is placed
// on the obstacle frame (through a turned joint), so the piece is given in the obstacle frame.
struct HandCase {
  ObstacleModel obstacle;
  Vector3d a, b;  // the arm core in the obstacle frame
  double r;
  ArmGeometry geometry;
};

GeometryDistance handDistance(const HandCase& c) {
  RobotModel robot = pieceRobot(c.a, c.b, c.r, c.geometry);
  const double q = 0.7;  // the joint turns the link back onto the obstacle frame
  robot.joints[0].X_parent_joint = c.obstacle.X_W_O * Eigen::AngleAxisd(-q, Vector3d::UnitZ());
  CollisionWorld world(robot, {c.obstacle});
  const std::vector<Isometry3d> X_W_L = poseArm(robot, jointValues({q}), &world);
  EXPECT_TRUE(X_W_L[0].isApprox(c.obstacle.X_W_O, 1e-12));
  return world.distance(c.geometry, 0, 0);
}

// Checks one hand case against the expected values given in the obstacle frame.
void expectHand(const HandCase& c, const CoreSd& core_O, const Polytope* hull = nullptr) {
  const GeometryDistance g = handDistance(c);
  const Isometry3d& X = c.obstacle.X_W_O;
  const Expected x = fromCore(core_O, c.r, X);
  const auto obstacle_sd_O = obstacleSdInFrame(c.obstacle, hull);
  const Vector3d a_W = X * c.a, b_W = X * c.b;
  const Errors err = compare(
      g, x, [&](const Vector3d& p) { return obstacle_sd_O(X.inverse() * p); },
      [&](const Vector3d& p) { return (p - closestOnSegment(p, a_W, b_W)).norm() - c.r; });
  for (int i = 0; i < Errors::kCount; ++i) {
    EXPECT_LE(err.e[i], kTol) << Errors::kNames[i] << " (" << toString(c.obstacle.shape)
                              << ", arm " << str(c.a) << "-" << str(c.b) << " r=" << c.r
                              << "): " << describe(g, x);
  }
  EXPECT_EQ(g.link, 0);
  EXPECT_EQ(g.geometry, 0);
  EXPECT_EQ(g.obstacle, 0);
}

// A hand-written expectation in the obstacle frame: distance, normal, witness on the obstacle.
CoreSd handCore(double core_sd, const Vector3d& n, const Vector3d& q, bool witness_unique = true) {
  CoreSd c;
  c.sd = core_sd;
  c.n = n.normalized();
  c.q = q;
  c.witness_unique = witness_unique;
  return c;
}

const Isometry3d kObstaclePose = pose(Vector3d(0.4, -0.3, 0.8), 0.6, Vector3d(1, 2, 3));

// ---------------------------------------------------------------------------------------------
// Random sweeps.

class Rng {
 public:
  explicit Rng(unsigned seed) : gen_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  Vector3d inBox(const Vector3d& h) {
    return Vector3d(uniform(-h.x(), h.x()), uniform(-h.y(), h.y()), uniform(-h.z(), h.z()));
  }
  Vector3d unit() {
    std::normal_distribution<double> n;
    return Vector3d(n(gen_), n(gen_), n(gen_)).normalized();
  }
  Matrix3d rotation() {
    std::normal_distribution<double> n;
    return Eigen::Quaterniond(n(gen_), n(gen_), n(gen_), n(gen_)).normalized().toRotationMatrix();
  }
  Isometry3d pose(double extent) {
    Isometry3d X = Isometry3d::Identity();
    X.linear() = rotation();
    X.translation() = inBox(Vector3d::Constant(extent));
    return X;
  }
  bool coin() { return uniform(0, 1) < 0.5; }

 private:
  std::mt19937 gen_;
};

// One random case: the arm piece (a capsule in its link frame, a point when a == b) goes to a
// random joint frame and joint angle; the obstacle is then turned randomly and placed so that
// the piece's midpoint lands at `mid_O` in the obstacle frame.
struct RandomCase {
  ObstacleModel obstacle;
  Vector3d a_L, b_L;
  double r = 0;
  ArmGeometry geometry = ArmGeometry::kCapsules;
  Vector3d mid_O = Vector3d::Zero();
};

using CoreFn = std::function<CoreSd(const Vector3d& a_O, const Vector3d& b_O)>;

// Measures one random case and adds it to `sweep`, unless `keep` rejects its expected result
// (returns whether it was kept).
bool runRandomCase(const RandomCase& c, const CoreFn& core,
                   const std::function<double(const Vector3d&)>& obstacle_sd_O, Rng* rng,
                   Sweep* sweep, const std::function<bool(const CoreSd&)>& keep = nullptr) {
  RobotModel robot = pieceRobot(c.a_L, c.b_L, c.r, c.geometry);
  robot.joints[0].X_parent_joint = rng->pose(1.0);
  CollisionWorld world(robot, {c.obstacle});
  const Isometry3d X_W_L = poseArm(robot, jointValues({rng->uniform(-std::numbers::pi, std::numbers::pi)}), &world)[0];
  const Vector3d a_W = X_W_L * c.a_L, b_W = X_W_L * c.b_L;
  Isometry3d X_W_O = Isometry3d::Identity();
  X_W_O.linear() = rng->rotation();
  X_W_O.translation() = 0.5 * (a_W + b_W) - X_W_O.linear() * c.mid_O;
  world.setObstaclePose(0, X_W_O);

  const Isometry3d X_O_W = X_W_O.inverse();
  const Vector3d a_O = X_O_W * a_W, b_O = X_O_W * b_W;
  const CoreSd expected_core = core(a_O, b_O);
  if (keep && !keep(expected_core)) return false;
  const Expected x = fromCore(expected_core, c.r, X_W_O);
  const GeometryDistance g = world.distance(c.geometry, 0, 0);
  const Errors err = compare(
      g, x, [&](const Vector3d& p) { return obstacle_sd_O(X_O_W * p); },
      [&](const Vector3d& p) { return (p - closestOnSegment(p, a_W, b_W)).norm() - c.r; });
  sweep->add(err, [&] {
    std::ostringstream s;
    s.precision(12);
    s << toString(c.obstacle.shape) << " h=" << str(c.obstacle.half_extents)
      << " R=" << c.obstacle.radius << " L=" << c.obstacle.length << " margin=" << c.obstacle.margin
      << "; arm " << (c.geometry == ArmGeometry::kPoints ? "point " : "capsule ") << str(a_O)
      << "-" << str(b_O) << " (obstacle frame) r=" << c.r << "; " << describe(g, x);
    return s.str();
  });
  return true;
}

// A random arm piece: a sphere (as a zero-length capsule or a collision point) or a capsule.
void randomPiece(Rng* rng, bool sphere, double max_length, RandomCase* c) {
  c->a_L = rng->inBox(Vector3d::Constant(0.2));
  if (sphere) {
    c->b_L = c->a_L;
    c->geometry = rng->coin() ? ArmGeometry::kPoints : ArmGeometry::kCapsules;
  } else {
    c->b_L = c->a_L + rng->uniform(0.02, max_length) * rng->unit();
    c->geometry = ArmGeometry::kCapsules;
  }
  c->r = rng->uniform(0.005, 0.1);
}

// ---------------------------------------------------------------------------------------------
// Sphere - box.

TEST(CollisionWorld, SphereBoxHandCases) {
  const Vector3d h(0.3, 0.2, 0.1);
  const ObstacleModel box = boxObstacle(h, kObstaclePose);
  const double r = 0.05;
  for (ArmGeometry g : {ArmGeometry::kCapsules, ArmGeometry::kPoints}) {
    SCOPED_TRACE(g == ArmGeometry::kPoints ? "points" : "capsules");
    auto run = [&](const Vector3d& c, const CoreSd& core) { expectHand({box, c, c, r, g}, core); };
    // outside a face, an edge and a corner
    run(Vector3d(0.45, 0.05, -0.02), handCore(0.15, Vector3d::UnitX(), Vector3d(0.3, 0.05, -0.02)));
    run(Vector3d(0.36, 0.28, 0.03), handCore(0.1, Vector3d(0.6, 0.8, 0), Vector3d(0.3, 0.2, 0.03)));
    run(Vector3d(0.32, -0.23, 0.16),
        handCore(0.07, Vector3d(0.02, -0.03, 0.06), Vector3d(0.3, -0.2, 0.1)));
    // overlapping with the centre outside, then inside: the depth is to the nearest face
    run(Vector3d(0.33, 0, 0), handCore(0.03, Vector3d::UnitX(), Vector3d(0.3, 0, 0)));
    run(Vector3d(0, -0.19, 0.01), handCore(-0.01, -Vector3d::UnitY(), Vector3d(0, -0.2, 0.01)));
    run(Vector3d(0.25, 0, 0.02), handCore(-0.05, Vector3d::UnitX(), Vector3d(0.3, 0, 0.02)));
    run(Vector3d(0.28, 0.17, 0.05), handCore(-0.02, Vector3d::UnitX(), Vector3d(0.3, 0.17, 0.05)));
    run(Vector3d(0.1, 0.05, -0.06), handCore(-0.04, -Vector3d::UnitZ(), Vector3d(0.1, 0.05, -0.1)));
    run(Vector3d(-0.02, 0.01, 0.003),
        handCore(-0.097, Vector3d::UnitZ(), Vector3d(-0.02, 0.01, 0.1)));
  }
}

TEST(CollisionWorld, SphereBoxRandomOutsideAndInside) {
  Rng rng(20240611);
  Sweep sweep("sphere-box");
  for (int i = 0; i < 1500; ++i) {
    RandomCase c;
    const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
    c.obstacle = boxObstacle(h);
    randomPiece(&rng, true, 0, &c);
    c.mid_O = rng.inBox(h + Vector3d::Constant(0.25));
    runRandomCase(
        c, [&](const Vector3d& a, const Vector3d&) { return fromPoint(a, pointBox(a, h)); },
        obstacleSdInFrame(c.obstacle), &rng, &sweep);
  }
  sweep.expectWithin(kTol);
}

TEST(CollisionWorld, SphereBoxRandomCentreInside) {
  Rng rng(7);
  Sweep sweep("sphere-box, centre inside");
  for (int i = 0; i < 600; ++i) {
    RandomCase c;
    const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
    c.obstacle = boxObstacle(h);
    randomPiece(&rng, true, 0, &c);
    c.mid_O = rng.inBox(h);
    runRandomCase(
        c, [&](const Vector3d& a, const Vector3d&) { return fromPoint(a, pointBox(a, h)); },
        obstacleSdInFrame(c.obstacle), &rng, &sweep);
  }
  sweep.expectWithin(kTol);
}

// ---------------------------------------------------------------------------------------------
// Capsule - box (and the same box as a hull of its corners).

TEST(CollisionWorld, CapsuleBoxHandCases) {
  const Vector3d h(0.3, 0.2, 0.1);
  const ObstacleModel box = boxObstacle(h, kObstaclePose);
  const double r = 0.05;
  auto run = [&](const Vector3d& a, const Vector3d& b, const CoreSd& core) {
    expectHand({box, a, b, r, ArmGeometry::kCapsules}, core);
  };
  // parallel to the top face, over it: touches along a stretch
  run(Vector3d(-0.1, 0.05, 0.25), Vector3d(0.15, 0.05, 0.25),
      handCore(0.15, Vector3d::UnitZ(), Vector3d(0, 0.05, 0.1), false));
  // crossing over the edge x = 0.3, z = 0.1 at distance 0.12 from it, at right angles to it
  const Vector3d e(0.3, 0.04, 0.1);
  const Vector3d out = Vector3d(1, 0, 1).normalized(), along = Vector3d(1, 0, -1).normalized();
  run(e + 0.12 * out - 0.2 * along, e + 0.12 * out + 0.25 * along, handCore(0.12, out, e));
  // skew over the same edge
  const Vector3d skew = Vector3d(1, 0.7, -1).normalized();
  {
    // the segment's nearest point to the edge line; the edge runs along y
    const Vector3d p0 = e + 0.12 * out;
    run(p0 - 0.1 * skew, p0 + 0.1 * skew, handCore(0.12, out, e));
  }
  // overlapping, the core apart: above the top face by less than the radius
  run(Vector3d(-0.2, 0, 0.13), Vector3d(0.1, 0.1, 0.13),
      handCore(0.03, Vector3d::UnitZ(), Vector3d(0, 0, 0.1), false));
  // piercing the top face at right angles
  run(Vector3d(0.05, 0.02, 0.05), Vector3d(0.05, 0.02, 0.3),
      handCore(-0.05, Vector3d::UnitZ(), Vector3d(0.05, 0.02, 0.1)));
  // inside, parallel to the top face, nearest to it
  run(Vector3d(-0.2, 0, 0.03), Vector3d(0.2, 0.05, 0.03),
      handCore(-0.07, Vector3d::UnitZ(), Vector3d(0, 0, 0.1), false));
  // inside, along z, nearest to the face y = 0.2
  run(Vector3d(0.1, 0.17, -0.05), Vector3d(0.1, 0.17, 0.05),
      handCore(-0.03, Vector3d::UnitY(), Vector3d(0.1, 0.2, 0), false));
}

void capsuleBoxSweep(unsigned seed, bool inside, bool as_hull, int count) {
  Rng rng(seed);
  Sweep sweep(std::string("capsule-") + (as_hull ? "box hull" : "box") +
              (inside ? ", core inside" : ""));
  for (int i = 0; i < count; ++i) {
    RandomCase c;
    const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
    c.obstacle = as_hull ? hullObstacle(boxCorners(h)) : boxObstacle(h);
    randomPiece(&rng, false, inside ? 1.5 * h.minCoeff() : 0.5, &c);
    c.mid_O = inside ? Vector3d(0.5 * rng.inBox(h)) : rng.inBox(h + Vector3d::Constant(0.25));
    runRandomCase(
        c, [&](const Vector3d& a, const Vector3d& b) { return segmentBox(a, b, h); },
        [h](const Vector3d& p) { return pointBox(p, h).sd; }, &rng, &sweep);
  }
  sweep.expectWithin(kTol);
}

TEST(CollisionWorld, CapsuleBoxRandomOutsideAndInside) { capsuleBoxSweep(11, false, false, 1200); }
TEST(CollisionWorld, CapsuleBoxRandomCoreInside) { capsuleBoxSweep(12, true, false, 500); }
TEST(CollisionWorld, CapsuleBoxHullRandom) { capsuleBoxSweep(13, false, true, 800); }

// ---------------------------------------------------------------------------------------------
// Sphere - hull.

TEST(CollisionWorld, SphereBoxHullMatchesBox) {
  Rng rng(21);
  Sweep sweep("sphere-box hull");
  for (int i = 0; i < 1200; ++i) {
    RandomCase c;
    const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
    const double margin = i % 3 == 0 ? rng.uniform(0.005, 0.03) : 0.0;
    c.obstacle = hullObstacle(boxCorners(h), margin);
    randomPiece(&rng, true, 0, &c);
    c.mid_O = i % 4 == 0 ? rng.inBox(h) : rng.inBox(h + Vector3d::Constant(0.25));
    runRandomCase(
        c,
        [&](const Vector3d& a, const Vector3d&) {
          PointSd s = pointBox(a, h);  // the margin grows the box by a ball
          s.sd -= margin;
          s.q += margin * s.n;
          return fromPoint(a, s);
        },
        [h, margin](const Vector3d& p) { return pointBox(p, h).sd - margin; }, &rng, &sweep);
  }
  sweep.expectWithin(kTol);
}

Polytope tetrahedron() {
  return makePolytope({Vector3d(-0.1, -0.1, -0.1), Vector3d(0.3, -0.05, -0.1),
                       Vector3d(-0.05, 0.25, -0.08), Vector3d(0.02, 0.03, 0.28)},
                      {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
}

TEST(CollisionWorld, SphereTetrahedronHandCases) {
  const Polytope P = makePolytope({Vector3d(0, 0, 0), Vector3d(0.3, 0, 0), Vector3d(0, 0.3, 0),
                                   Vector3d(0, 0, 0.3)},
                                  {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
  const ObstacleModel hull = hullObstacle(P.vertices, 0, kObstaclePose);
  const double r = 0.02;
  auto run = [&](const Vector3d& c, const CoreSd& core) {
    expectHand({hull, c, c, r, ArmGeometry::kPoints}, core, &P);
  };
  const Vector3d diag = Vector3d::Ones().normalized();
  run(Vector3d(0.1, 0.1, 0.1) + 0.2 * diag, handCore(0.2, diag, Vector3d(0.1, 0.1, 0.1)));
  run(Vector3d(0.1, 0.1, -0.07), handCore(0.07, -Vector3d::UnitZ(), Vector3d(0.1, 0.1, 0)));
  run(Vector3d(-0.03, -0.04, 0.1), handCore(0.05, Vector3d(-0.03, -0.04, 0), Vector3d(0, 0, 0.1)));
  run(Vector3d(-0.02, -0.02, -0.01), handCore(0.03, Vector3d(-2, -2, -1), Vector3d(0, 0, 0)));
  run(Vector3d(0.05, 0.06, 0.03), handCore(-0.03, -Vector3d::UnitZ(), Vector3d(0.05, 0.06, 0)));
}

TEST(CollisionWorld, SphereTetrahedronRandom) {
  const Polytope P = tetrahedron();
  Rng rng(22);
  Sweep sweep("sphere-tetrahedron");
  for (int i = 0; i < 1200; ++i) {
    RandomCase c;
    c.obstacle = hullObstacle(P.vertices);
    randomPiece(&rng, true, 0, &c);
    c.mid_O = Vector3d(0.05, 0.05, 0.02) + rng.inBox(Vector3d::Constant(i % 3 == 0 ? 0.1 : 0.45));
    runRandomCase(
        c, [&](const Vector3d& a, const Vector3d&) { return fromPoint(a, pointPolytope(a, P)); },
        obstacleSdInFrame(c.obstacle, &P), &rng, &sweep);
  }
  sweep.expectWithin(kTol);
}

// A hull of 2000 points on a sphere (40 rings of 50): its facets are the trapezoids between
// rings and the two flat ring caps, so its distances are known exactly and lie between the
// sphere's and those of the sphere shrunk to the hull's inradius.
TEST(CollisionWorld, SphereHullOf2000PointsOnASphere) {
  const double R = 0.25;
  const int rings = 40, sectors = 50;
  std::vector<Vector3d> v;
  auto vertex = [&](int i, int j) { return v[i * sectors + (j % sectors)]; };
  for (int i = 0; i < rings; ++i) {
    const double th = std::numbers::pi * (i + 0.5) / rings;
    for (int j = 0; j < sectors; ++j) {
      const double ph = 2 * std::numbers::pi * j / sectors;
      v.emplace_back(R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph),
                     R * std::cos(th));
    }
  }
  ASSERT_EQ(v.size(), 2000u);
  struct Facet {
    Vector3d n;
    double d;
    std::vector<Vector3d> corners;  // counter-clockwise seen from outside
  };
  std::vector<Facet> facets;
  for (int i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < sectors; ++j) {
      Facet f;
      f.corners = {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)};
      f.n = (f.corners[2] - f.corners[0]).cross(f.corners[3] - f.corners[1]).normalized();
      if (f.n.dot(f.corners[0]) < 0) f.n = -f.n;
      f.d = f.n.dot(f.corners[0]);
      facets.push_back(f);
    }
  }
  for (int cap : {0, rings - 1}) {
    Facet f;
    f.n = Vector3d(0, 0, cap == 0 ? 1.0 : -1.0);
    f.d = R * std::cos(std::numbers::pi * 0.5 / rings);
    for (int j = 0; j < sectors; ++j) f.corners.push_back(vertex(cap, j));
    facets.push_back(f);
  }
  // these are the hull's facets: every vertex behind every facet plane, every corner on its own
  double r_in = kInf;
  for (const Facet& f : facets) {
    r_in = std::min(r_in, f.d);
    for (const Vector3d& c : f.corners) ASSERT_NEAR(f.n.dot(c), f.d, 1e-12);
    double highest = -kInf;
    for (const Vector3d& p : v) highest = std::max(highest, f.n.dot(p) - f.d);
    ASSERT_LE(highest, 1e-12);
  }
  ASSERT_GT(r_in, R - 1e-3);
  ASSERT_LT(r_in, R);
  auto inFacet = [](const Facet& f, const Vector3d& p) {
    const std::size_t n = f.corners.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vector3d& c0 = f.corners[k];
      const Vector3d& c1 = f.corners[(k + 1) % n];
      if (f.n.dot((c1 - c0).cross(p - c0)) < 0) return false;
    }
    return true;
  };

  const Isometry3d X_W_O = pose(Vector3d(0.2, 0.5, 0.3), 1.1, Vector3d(-1, 0.5, 2));
  const double r = 0.03;
  RobotModel robot = oneLinkRobot({}, {{0, Vector3d(0.1, 0, 0), r}});
  CollisionWorld world(robot, {hullObstacle(v, 0, X_W_O)});
  Rng rng(23);
  // places the collision point at c_O in the obstacle frame and measures
  auto measure = [&](const Vector3d& c_O) {
    const Vector3d c_W = X_W_O * c_O;
    robot.joints[0].X_parent_joint = rng.pose(1.0);
    const double q = rng.uniform(-std::numbers::pi, std::numbers::pi);
    KinematicsData data(robot);
    forwardKinematics(robot, jointValues({q}), &data);
    // move the joint frame so that the point lands on c_W
    robot.joints[0].X_parent_joint.translation() += c_W - data.X_W_L[0] * robot.points[0].p_L;
    forwardKinematics(robot, jointValues({q}), &data);
    EXPECT_LT((data.X_W_L[0] * robot.points[0].p_L - c_W).norm(), 1e-12);
    world.setArmPose(data);
    return world.distance(ArmGeometry::kPoints, 0, 0);
  };

  // exact: on the normal through a facet at its foot point
  int exact = 0;
  for (int k = 0; k < 40; ++k) {
    const Facet& f = facets[static_cast<std::size_t>(rng.uniform(0, 1) * (facets.size() - 1))];
    const Vector3d foot = f.d * f.n;
    ASSERT_TRUE(inFacet(f, foot));
    const double gap = rng.uniform(-0.5 * r, 0.2);
    const GeometryDistance g = measure(foot + (gap + r) * f.n);
    EXPECT_NEAR(g.distance, gap, kTol);
    EXPECT_LT((g.n_W - X_W_O.linear() * f.n).norm(), kTol) << str(g.n_W);
    EXPECT_LT((g.p_W_obstacle - X_W_O * foot).norm(), kTol) << str(g.p_W_obstacle);
    EXPECT_LT((g.p_W_arm - X_W_O * (foot + gap * f.n)).norm(), kTol) << str(g.p_W_arm);
    ++exact;
  }
  EXPECT_EQ(exact, 40);

  // any direction, outside and inside: certified by the support of the reported normal, and
  // bounded by the sphere and the inscribed sphere
  Sweep sweep("sphere-2000 vertex hull");
  for (int k = 0; k < 300; ++k) {
    const Vector3d u = rng.unit();
    const double D = k % 3 == 0 ? rng.uniform(0, R - 0.01) : rng.uniform(R + 0.001, R + 0.3);
    const Vector3d c_O = D * u;
    const GeometryDistance g = measure(c_O);
    // exact closed form inside: the nearest facet plane
    double core = kInf;
    if (D < r_in) {
      for (const Facet& f : facets) core = std::min(core, f.d - f.n.dot(c_O));
      core = -core;
    }
    const Vector3d n_O = X_W_O.linear().transpose() * g.n_W;
    const Vector3d p_O = X_W_O.inverse() * g.p_W_obstacle;
    double support = -kInf, outside = -kInf;
    for (const Vector3d& p : v) support = std::max(support, n_O.dot(p));
    for (const Facet& f : facets) outside = std::max(outside, f.n.dot(p_O) - f.d);
    Errors err;
    err.e[0] = D < r_in ? std::abs(g.distance - (core - r))
                        : std::max({0.0, (D - R - r) - g.distance, g.distance - (D - r_in - r)});
    err.e[1] = std::abs(support - n_O.dot(p_O));  // the witness is a support point along n
    err.e[2] = std::abs(outside);                  // on the hull's boundary
    err.e[3] = (g.p_W_arm - g.p_W_obstacle - g.distance * g.n_W).norm();
    err.e[4] = std::abs((X_W_O.inverse() * g.p_W_arm - c_O).norm() - r);
    err.e[5] = std::abs(g.n_W.norm() - 1);
    sweep.add(err, [&] {
      std::ostringstream s;
      s.precision(12);
      s << "centre " << str(c_O) << " (|c| = " << D << "), exact inside " << core - r
        << ", got d=" << g.distance << " n=" << str(n_O) << " p_obs=" << str(p_O);
      return s.str();
    });
  }
  sweep.expectWithin(kTol);
}

// ---------------------------------------------------------------------------------------------
// Capsule - capsule, sphere - sphere, sphere - capsule.

TEST(CollisionWorld, CapsuleCapsuleHandCases) {
  const ObstacleModel cap = capsuleObstacle(0.05, 0.4, kObstaclePose);  // axis z in [-0.2, 0.2]
  const double r = 0.03;
  auto run = [&](const Vector3d& a, const Vector3d& b, const CoreSd& core) {
    expectHand({cap, a, b, r, ArmGeometry::kCapsules}, core);
  };
  // parallel, side by side
  run(Vector3d(0.2, 0, -0.1), Vector3d(0.2, 0, 0.3),
      handCore(0.15, Vector3d::UnitX(), Vector3d(0.05, 0, 0), false));
  // skew, at right angles
  run(Vector3d(0.15, -0.2, 0.05), Vector3d(0.15, 0.2, 0.05),
      handCore(0.1, Vector3d::UnitX(), Vector3d(0.05, 0, 0.05)));
  // skew at an angle
  {
    const Vector3d dir = Vector3d(0.3, 1, 0.4).normalized();
    const Vector3d n = Vector3d::UnitZ().cross(dir).normalized();
    const Vector3d p = Vector3d(0, 0, 0.08) + 0.12 * n;
    run(p - 0.1 * dir, p + 0.15 * dir, handCore(0.07, n, Vector3d(0, 0, 0.08) + 0.05 * n));
  }
  // end to end, collinear
  run(Vector3d(0, 0, 0.3), Vector3d(0, 0, 0.5),
      handCore(0.05, Vector3d::UnitZ(), Vector3d(0, 0, 0.25)));
  // overlapping, the axes apart
  run(Vector3d(0.04, -0.2, 0.05), Vector3d(0.04, 0.2, 0.05),
      handCore(-0.01, Vector3d::UnitX(), Vector3d(0.05, 0, 0.05)));
  run(Vector3d(0.005, -0.2, 0.05), Vector3d(0.005, 0.2, 0.05),
      handCore(-0.045, Vector3d::UnitX(), Vector3d(0.05, 0, 0.05)));
  // the axes cross: the depth is both radii, the normal across both axes (either sign)
  {
    CoreSd c = segmentCapsule(Vector3d(-0.2, 0, 0.05), Vector3d(0.2, 0, 0.05), 0.05, 0.2);
    ASSERT_NEAR(c.sd, -0.05, 1e-15);
    ASSERT_LT((c.normal_axis.cwiseAbs() - Vector3d::UnitY()).norm(), 1e-15);
    run(Vector3d(-0.2, 0, 0.05), Vector3d(0.2, 0, 0.05), c);
    const Vector3d d = Vector3d(1, 0.5, 0.3).normalized();
    c = segmentCapsule(Vector3d(0, 0, -0.1) - 0.15 * d, Vector3d(0, 0, -0.1) + 0.1 * d, 0.05, 0.2);
    run(Vector3d(0, 0, -0.1) - 0.15 * d, Vector3d(0, 0, -0.1) + 0.1 * d, c);
  }
}

TEST(CollisionWorld, CapsuleCapsuleRandom) {
  Rng rng(31);
  Sweep sweep("capsule-capsule");
  for (int i = 0; i < 1200; ++i) {
    RandomCase c;
    const double R = rng.uniform(0.01, 0.15), L = rng.uniform(0, 0.6);
    c.obstacle = capsuleObstacle(R, L);
    randomPiece(&rng, false, 0.5, &c);
    c.mid_O = rng.inBox(Vector3d(R + 0.2, R + 0.2, 0.5 * L + R + 0.2));
    runRandomCase(
        c, [&](const Vector3d& a, const Vector3d& b) { return segmentCapsule(a, b, R, 0.5 * L); },
        obstacleSdInFrame(c.obstacle), &rng, &sweep);
  }
  sweep.expectWithin(kTol);
}

TEST(CollisionWorld, SphereSphereAndSphereCapsule) {
  const ObstacleModel ball = sphereObstacle(0.1, kObstaclePose);
  const double r = 0.05;
  const Vector3d u = Vector3d(1, -2, 0.5).normalized();
  for (ArmGeometry g : {ArmGeometry::kCapsules, ArmGeometry::kPoints}) {
    for (double D : {0.3, 0.2, 0.151, 0.12, 0.05, 0.01}) {
      SCOPED_TRACE(D);
      expectHand({ball, D * u, D * u, r, g}, handCore(D - 0.1, u, 0.1 * u));
    }
    // concentric: any normal, depth the sum of the radii
    const GeometryDistance d = handDistance({ball, Vector3d::Zero(), Vector3d::Zero(), r, g});
    EXPECT_NEAR(d.distance, -0.15, kTol);
    EXPECT_NEAR(d.n_W.norm(), 1, kTol);
  }
  Rng rng(32);
  Sweep sweep("sphere-sphere and sphere-capsule");
  for (int i = 0; i < 1000; ++i) {
    RandomCase c;
    const double R = rng.uniform(0.01, 0.2), L = i % 2 ? rng.uniform(0, 0.5) : 0.0;
    c.obstacle = i % 2 ? capsuleObstacle(R, L) : sphereObstacle(R);
    randomPiece(&rng, i % 4 < 2, 0.4, &c);
    c.mid_O = rng.inBox(Vector3d(R + 0.2, R + 0.2, 0.5 * L + R + 0.2));
    runRandomCase(
        c,
        [&](const Vector3d& a, const Vector3d& b) {
          // a sphere is a capsule of zero length
          return a == b && L == 0 ? fromPoint(a, pointSphere(a, R)) : segmentCapsule(a, b, R, 0.5 * L);
        },
        obstacleSdInFrame(c.obstacle), &rng, &sweep);
  }
  sweep.expectWithin(kTol);
}

// ---------------------------------------------------------------------------------------------
// Sphere - cylinder.

TEST(CollisionWorld, SphereCylinderHandCases) {
  const ObstacleModel cyl = cylinderObstacle(0.1, 0.4, kObstaclePose);  // z in [-0.2, 0.2]
  const double r = 0.04;
  for (ArmGeometry g : {ArmGeometry::kCapsules, ArmGeometry::kPoints}) {
    SCOPED_TRACE(g == ArmGeometry::kPoints ? "points" : "capsules");
    auto run = [&](const Vector3d& c, const CoreSd& core) { expectHand({cyl, c, c, r, g}, core); };
    const Vector3d u = Vector3d(0.6, -0.8, 0);
    run(0.2 * u + Vector3d(0, 0, 0.05), handCore(0.1, u, 0.1 * u + Vector3d(0, 0, 0.05)));
    run(Vector3d(0.03, 0.02, 0.3), handCore(0.1, Vector3d::UnitZ(), Vector3d(0.03, 0.02, 0.2)));
    run(Vector3d(0.02, -0.05, -0.23), handCore(0.03, -Vector3d::UnitZ(), Vector3d(0.02, -0.05, -0.2)));
    run(0.13 * u + Vector3d(0, 0, 0.24),
        handCore(0.05, Vector3d(0.03 * u.x(), 0.03 * u.y(), 0.04), 0.1 * u + Vector3d(0, 0, 0.2)));
    run(0.12 * u, handCore(0.02, u, 0.1 * u));                           // overlapping the side
    run(0.08 * u, handCore(-0.02, u, 0.1 * u));                          // inside, near the side
    run(Vector3d(0, 0.02, 0.18), handCore(-0.02, Vector3d::UnitZ(), Vector3d(0, 0.02, 0.2)));
    run(Vector3d(0.01, 0.0, -0.05), handCore(-0.09, Vector3d::UnitX(), Vector3d(0.1, 0, -0.05)));
  }
}

TEST(CollisionWorld, SphereCylinderRandomOutsideAndInside) {
  Rng rng(41);
  Sweep sweep("sphere-cylinder");
  for (int i = 0; i < 1500; ++i) {
    RandomCase c;
    const double R = rng.uniform(0.03, 0.3), L = rng.uniform(0.05, 0.8);
    c.obstacle = cylinderObstacle(R, L);
    randomPiece(&rng, true, 0, &c);
    c.mid_O = i % 4 == 0 ? rng.inBox(Vector3d(0.7 * R, 0.7 * R, 0.5 * L))
                         : rng.inBox(Vector3d(R + 0.2, R + 0.2, 0.5 * L + 0.2));
    runRandomCase(
        c,
        [&](const Vector3d& a, const Vector3d&) {
          return fromPoint(a, pointCylinder(a, R, 0.5 * L));
        },
        obstacleSdInFrame(c.obstacle), &rng, &sweep);
  }
  sweep.expectWithin(kTol);
}

// The nearest point of a segment to a cylinder (R, z in [-H, H]) by ternary search on the convex
// signed distance along it (apart only: a penetrating segment is not the deepest of its points).
CoreSd segmentCylinderApart(const Vector3d& a, const Vector3d& b, double R, double H) {
  auto sd = [&](double s) { return pointCylinder(a + s * (b - a), R, H).sd; };
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    (sd(m1) < sd(m2) ? hi : lo) = sd(m1) < sd(m2) ? m2 : m1;
  }
  const Vector3d p = a + 0.5 * (lo + hi) * (b - a);
  CoreSd c = fromPoint(p, pointCylinder(p, R, H));
  // along the side or over a cap, a segment parallel to it touches along a stretch
  const Vector3d u = (b - a).normalized();
  c.witness_unique = std::abs(u.z()) > 1e-3 && std::abs(u.z()) < 1 - 1e-6;
  return c;
}

TEST(CollisionWorld, CapsuleCylinderHandCases) {
  const ObstacleModel cyl = cylinderObstacle(0.1, 0.4, kObstaclePose);  // z in [-0.2, 0.2]
  const double r = 0.03;
  auto run = [&](const Vector3d& a, const Vector3d& b, const CoreSd& core) {
    expectHand({cyl, a, b, r, ArmGeometry::kCapsules}, core);
  };
  // beside the side, parallel to the axis
  run(Vector3d(0.25, 0, -0.1), Vector3d(0.25, 0, 0.1),
      handCore(0.15, Vector3d::UnitX(), Vector3d(0.1, 0, 0), false));
  // over the cap, across it
  run(Vector3d(-0.2, 0.05, 0.3), Vector3d(0.2, 0.05, 0.3),
      handCore(0.1, Vector3d::UnitZ(), Vector3d(0, 0.05, 0.2), false));
  // over the rim at right angles to it, in a meridian plane
  {
    const Vector3d rim(0.1, 0, 0.2);
    const Vector3d out = Vector3d(1, 0, 1).normalized(), along = Vector3d(1, 0, -1).normalized();
    run(rim + 0.08 * out - 0.1 * along, rim + 0.08 * out + 0.12 * along, handCore(0.08, out, rim));
  }
  // overlapping the side with the core apart
  run(Vector3d(0.12, -0.1, 0.05), Vector3d(0.12, 0.1, 0.05),
      handCore(0.02, Vector3d::UnitX(), Vector3d(0.1, 0, 0.05)));
  // piercing the side radially: pushed out along the radius by the inner end's depth
  run(Vector3d(0.05, 0, 0), Vector3d(0.3, 0, 0),
      handCore(-0.05, Vector3d::UnitX(), Vector3d(0.1, 0, 0)));
  // inside, parallel to the axis: out through the side (the cap is 0.05 away)
  {
    const Vector3d u = Vector3d(0.05, 0.02, 0).normalized();
    const double rho = std::hypot(0.05, 0.02);
    run(Vector3d(0.05, 0.02, -0.1), Vector3d(0.05, 0.02, 0.15),
        handCore(-(0.1 - rho), u, Vector3d(0.1 * u.x(), 0.1 * u.y(), 0), false));
  }
  // inside, tilted near the cap: the whole segment must clear the cap, its low end by 0.08
  // (out through the side it would be 0.09, and every direction in between is worse)
  run(Vector3d(0.01, 0, 0.12), Vector3d(0.03, 0.01, 0.16),
      handCore(-0.08, Vector3d::UnitZ(), Vector3d(0.01, 0, 0.2)));
}

TEST(CollisionWorld, CapsuleCylinderRandomApart) {
  Rng rng(42);
  Sweep sweep("capsule-cylinder, apart");
  int apart = 0;
  for (int i = 0; i < 1500 && apart < 800; ++i) {
    RandomCase c;
    const double R = rng.uniform(0.03, 0.3), L = rng.uniform(0.05, 0.8);
    c.obstacle = cylinderObstacle(R, L);
    randomPiece(&rng, false, 0.5, &c);
    c.mid_O = rng.inBox(Vector3d(R + 0.3, R + 0.3, 0.5 * L + 0.3));
    // only segments apart from the cylinder: the closed form does not cover penetration
    apart += runRandomCase(
        c, [&](const Vector3d& a, const Vector3d& b) { return segmentCylinderApart(a, b, R, 0.5 * L); },
        obstacleSdInFrame(c.obstacle), &rng, &sweep, [](const CoreSd& e) { return e.sd > 1e-9; });
  }
  EXPECT_GT(apart, 300);
  sweep.expectWithin(kTol);
}

// ---------------------------------------------------------------------------------------------
// The world: geometry bookkeeping, culling, protection and moving obstacles.

// Two links: link 0 with one capsule along its x axis, link 1 (0.5 further along x) with two.
RobotModel twoLinkRobot() {
  RobotModel robot;
  robot.name = "two_link";
  robot.joints = {revoluteJoint("j0"), revoluteJoint("j1")};
  robot.joints[1].X_parent_joint.translation() = Vector3d(0.5, 0, 0);
  robot.links.resize(2);
  robot.links[0].name = "l0";
  robot.links[0].capsules = {{Vector3d(0.05, 0, 0), Vector3d(0.45, 0, 0), 0.04}};
  robot.links[1].name = "l1";
  robot.links[1].capsules = {{Vector3d(0.05, 0, 0), Vector3d(0.3, 0, 0), 0.03},
                             {Vector3d(0.3, 0, 0), Vector3d(0.4, 0, 0.1), 0.02}};
  robot.points = {{0, Vector3d(0.25, 0, 0), 0.04}, {1, Vector3d(0.2, 0, 0), 0.03}};
  return robot;
}

TEST(CollisionWorld, GeometryOfEveryLinkFollowsTheJoints) {
  const RobotModel robot = twoLinkRobot();
  const ObstacleModel box = boxObstacle(Vector3d(0.1, 0.1, 0.1), pose(Vector3d(0.3, 0.6, 0), 0.3,
                                                                      Vector3d::UnitZ()));
  CollisionWorld world(robot, {box});
  ASSERT_EQ(world.capsules().size(), 3u);
  EXPECT_EQ(world.capsules()[0].link, 0);
  EXPECT_EQ(world.capsules()[1].link, 1);
  EXPECT_EQ(world.capsules()[2].link, 1);
  EXPECT_EQ(armCapsules(robot).size(), 3u);
  EXPECT_EQ(world.obstacles().size(), 1u);

  Rng rng(51);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    const VectorQ q = jointValues({rng.uniform(-std::numbers::pi, std::numbers::pi), rng.uniform(-std::numbers::pi, std::numbers::pi)});
    const std::vector<Isometry3d> X_W_L = poseArm(robot, q, &world);
    const Isometry3d X_O_W = box.X_W_O.inverse();
    for (int i = 0; i < 3; ++i) {
      const ArmCapsule& c = world.capsules()[i];
      const GeometryDistance g = world.distance(ArmGeometry::kCapsules, i, 0);
      EXPECT_EQ(g.link, c.link);
      EXPECT_EQ(g.geometry, i);
      EXPECT_EQ(g.obstacle, 0);
      const CoreSd core = segmentBox(X_O_W * (X_W_L[c.link] * c.capsule.p_L_a),
                                     X_O_W * (X_W_L[c.link] * c.capsule.p_L_b), box.half_extents);
      worst = std::max(worst, std::abs(g.distance - (core.sd - c.capsule.radius)));
    }
    for (int i = 0; i < 2; ++i) {
      const CollisionPointModel& p = robot.points[i];
      const GeometryDistance g = world.distance(ArmGeometry::kPoints, i, 0);
      EXPECT_EQ(g.link, p.link);
      EXPECT_EQ(g.geometry, i);
      const Vector3d c_O = X_O_W * (X_W_L[p.link] * p.p_L);
      worst = std::max(worst, std::abs(g.distance - (pointBox(c_O, box.half_extents).sd - p.radius)));
    }
  }
  EXPECT_LT(worst, kTol);
}

TEST(CollisionWorld, QueryCullsFarObstaclesAndFiltersUnprotected) {
  // one capsule along x from (0, 0, 0) to (0.4, 0, 0), radius 0.05, at q = 0
  const RobotModel robot = oneLinkRobot({{Vector3d(0, 0, 0), Vector3d(0.4, 0, 0), 0.05}},
                                        {{0, Vector3d(0.0, 0, 0), 0.05}, {0, Vector3d(0.4, 0, 0), 0.05}});
  std::vector<ObstacleModel> obstacles = {
      boxObstacle(Vector3d(0.1, 0.1, 0.1), pose(Vector3d(0.2, 0, 0.25), 0, Vector3d::UnitZ())),
      sphereObstacle(0.1, pose(Vector3d(0.2, 3.0, 0), 0, Vector3d::UnitZ())),
      cylinderObstacle(0.05, 0.3, pose(Vector3d(0.6, 0, 0), 0, Vector3d::UnitZ()))};
  obstacles[2].is_protected = false;
  CollisionWorld world(robot, obstacles);
  poseArm(robot, jointValues({0.0}), &world);
  // the closed forms: the box 0.1 above the capsule, the sphere 2.85 away, the cylinder 0.1
  const double expected[3] = {0.25 - 0.1 - 0.05, 3.0 - 0.1 - 0.05, 0.6 - 0.05 - 0.4 - 0.05};

  std::vector<GeometryDistance> out(5);  // stale entries are cleared
  out.reserve(16);
  auto obstaclesIn = [&](const std::vector<GeometryDistance>& d) {
    std::vector<int> ids;
    for (const GeometryDistance& g : d) ids.push_back(g.obstacle);
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  world.queryDistances(ArmGeometry::kCapsules, 0.3, false, &out);
  EXPECT_EQ(obstaclesIn(out), (std::vector<int>{0, 2}));
  for (const GeometryDistance& g : out) {
    EXPECT_NEAR(g.distance, expected[g.obstacle], kTol);
    EXPECT_EQ(g.geometry, 0);
    EXPECT_EQ(g.link, 0);
    const GeometryDistance direct = world.distance(ArmGeometry::kCapsules, 0, g.obstacle);
    EXPECT_EQ(g.distance, direct.distance);
    EXPECT_EQ(g.p_W_arm, direct.p_W_arm);
  }
  world.queryDistances(ArmGeometry::kCapsules, 0.3, true, &out);
  EXPECT_EQ(obstaclesIn(out), (std::vector<int>{0}));
  world.queryDistances(ArmGeometry::kCapsules, 0.01, false, &out);
  EXPECT_TRUE(out.empty());
  world.queryDistances(ArmGeometry::kCapsules, 5.0, false, &out);
  EXPECT_EQ(obstaclesIn(out), (std::vector<int>{0, 1, 2}));
  for (const GeometryDistance& g : out) EXPECT_NEAR(g.distance, expected[g.obstacle], kTol);
  world.queryDistances(ArmGeometry::kCapsules, 5.0, true, &out);
  EXPECT_EQ(obstaclesIn(out), (std::vector<int>{0, 1}));

  // points: the one at x = 0.4 is 0.1 from the cylinder; both are near the box
  world.queryDistances(ArmGeometry::kPoints, 0.3, false, &out);
  int cylinder_hits = 0;
  for (const GeometryDistance& g : out) {
    EXPECT_NE(g.obstacle, 1);
    if (g.obstacle == 2) {
      ++cylinder_hits;
      EXPECT_EQ(g.geometry, 1);
      EXPECT_NEAR(g.distance, 0.1, kTol);
    }
    if (g.obstacle == 0) {
      const Vector3d c(g.geometry == 0 ? 0.0 : 0.4, 0, 0);
      EXPECT_NEAR(g.distance, pointBox(c - Vector3d(0.2, 0, 0.25), Vector3d::Constant(0.1)).sd - 0.05,
                  kTol);
    }
  }
  EXPECT_EQ(cylinder_hits, 1);
  EXPECT_EQ(out.size(), 3u);  // both points to the box, one to the cylinder
}

TEST(CollisionWorld, SetObstaclePoseMovesTheObstacle) {
  const RobotModel robot = oneLinkRobot({{Vector3d(0, 0, 0), Vector3d(0.4, 0, 0), 0.05}});
  CollisionWorld world(robot, {sphereObstacle(0.1, pose(Vector3d(0.2, 3.0, 0), 0, Vector3d::UnitZ()))});
  poseArm(robot, jointValues({0.0}), &world);
  std::vector<GeometryDistance> out;
  world.queryDistances(ArmGeometry::kCapsules, 0.5, false, &out);
  EXPECT_TRUE(out.empty());
  EXPECT_NEAR(world.distance(ArmGeometry::kCapsules, 0, 0).distance, 2.85, kTol);

  // over the end of the capsule, then beside its middle
  const Isometry3d near = pose(Vector3d(0.6, 0, 0.1), 0.4, Vector3d(1, 1, 0));
  world.setObstaclePose(0, near);
  EXPECT_TRUE(world.obstacles()[0].X_W_O.isApprox(near));
  const double expected = std::hypot(0.2, 0.1) - 0.15;
  GeometryDistance g = world.distance(ArmGeometry::kCapsules, 0, 0);
  EXPECT_NEAR(g.distance, expected, kTol);
  EXPECT_LT((g.n_W - Vector3d(-0.2, 0, -0.1).normalized()).norm(), kTol);
  EXPECT_LT((g.p_W_obstacle - (Vector3d(0.6, 0, 0.1) + 0.1 * Vector3d(-0.2, 0, -0.1).normalized())).norm(), kTol);
  world.queryDistances(ArmGeometry::kCapsules, 0.5, false, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].distance, expected, kTol);

  world.setObstaclePose(0, pose(Vector3d(0.25, -0.12, 0), 0, Vector3d::UnitZ()));
  g = world.distance(ArmGeometry::kCapsules, 0, 0);
  EXPECT_NEAR(g.distance, 0.12 - 0.15, kTol);
  EXPECT_LT((g.n_W - Vector3d::UnitY()).norm(), kTol);
  EXPECT_LT((g.p_W_arm - Vector3d(0.25, -0.05, 0)).norm(), kTol);

  // and away again: culled
  world.setObstaclePose(0, pose(Vector3d(-2, 0, 0), 0, Vector3d::UnitZ()));
  world.queryDistances(ArmGeometry::kCapsules, 0.5, false, &out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace glissade
