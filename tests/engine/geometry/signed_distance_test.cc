// signedDistance: the exact signed distance between an arm piece (a sphere, or a capsule, as
// CollisionWorld builds them) and every obstacle shape (as makeObstacleShape builds it), checked
// against closed forms written independently of Bullet (tests/engine/geometry/closed_forms.h:
// distance, witness points and normal to 1e-6), over hand-picked cases and seeded random sweeps,
// with either shape first.
#include "signed_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "geometry/box_corners.h"
#include "geometry/closed_forms.h"
#include "geometry/obstacle_models.h"
#include "geometry/rng.h"
#include "glissade/controllers/geometry_distance.h"
#include "glissade/geometry/bullet_shapes.h"

namespace glissade {
namespace {

using glissade::testing::boxCorners;
using glissade::testing::boxObstacle;
using glissade::testing::capsuleObstacle;
using glissade::testing::closestOnSegment;
using glissade::testing::CoreSd;
using glissade::testing::cylinderObstacle;
using glissade::testing::fromPoint;
using glissade::testing::hullObstacle;
using glissade::testing::kInf;
using glissade::testing::kTol;
using glissade::testing::makePolytope;
using glissade::testing::pointBox;
using glissade::testing::pointCylinder;
using glissade::testing::pointPolytope;
using glissade::testing::PointSd;
using glissade::testing::pointSphere;
using glissade::testing::Polytope;
using glissade::testing::pose;
using glissade::testing::Rng;
using glissade::testing::segmentBox;
using glissade::testing::segmentCapsule;
using glissade::testing::sphereObstacle;

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kUnique = 1e-4;  // a nearest feature this much nearer than the next is unique [m]

std::string str(const Vector3d& v) {
  std::ostringstream s;
  s.precision(12);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// The expected result and how far the result is from it.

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
// The arm piece and one obstacle, measured by signedDistance.

// The arm piece as CollisionWorld builds it: with kCapsules a capsule a-b of radius r (a
// btCapsuleShapeZ along a-b, of zero length when a == b), with kPoints a sphere of radius r at a.
struct ArmPiece {
  std::unique_ptr<btConvexShape> shape;
  btTransform X_W;
};

ArmPiece armPiece(const Vector3d& a_W, const Vector3d& b_W, double r, ArmGeometry g) {
  if (g == ArmGeometry::kPoints) {
    return {std::make_unique<btSphereShape>(r), btTransform(btMatrix3x3::getIdentity(), toBt(a_W))};
  }
  const Vector3d axis = b_W - a_W;
  Isometry3d X = Isometry3d::Identity();
  X.translation() = 0.5 * (a_W + b_W);
  if (axis.norm() > 1e-12) {
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis.normalized())
                     .toRotationMatrix();
  }
  return {std::make_unique<btCapsuleShapeZ>(r, axis.norm()), toBt(X)};
}

// signedDistance between the arm piece and an obstacle's shape at X_W_O, as the world reports
// it; `obstacle_first` passes the obstacle as shape a (the result is swapped back).
GeometryDistance measure(const ArmPiece& arm, const btConvexShape& obstacle,
                         const Isometry3d& X_W_O, bool obstacle_first = false) {
  const btTransform X = toBt(X_W_O);
  ShapeDistance d = obstacle_first ? signedDistance(obstacle, X, *arm.shape, arm.X_W)
                                   : signedDistance(*arm.shape, arm.X_W, obstacle, X);
  EXPECT_TRUE(d.valid);
  if (obstacle_first) {
    std::swap(d.p_W_a, d.p_W_b);
    d.n_W_ba = -d.n_W_ba;
  }
  GeometryDistance g;
  g.distance = d.distance;
  g.p_W_arm = toEigen(d.p_W_a);
  g.p_W_obstacle = toEigen(d.p_W_b);
  g.n_W = toEigen(d.n_W_ba);
  return g;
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

// A hand-picked case: one arm piece and one obstacle, the piece given in the obstacle frame.
struct HandCase {
  ObstacleModel obstacle;
  Vector3d a, b;  // the arm core in the obstacle frame
  double r;
  ArmGeometry geometry;
  bool obstacle_first = false;  // the obstacle as signedDistance's shape a
};

GeometryDistance handDistance(const HandCase& c) {
  const Isometry3d& X = c.obstacle.X_W_O;
  const ArmPiece arm = armPiece(X * c.a, X * c.b, c.r, c.geometry);
  return measure(arm, *makeObstacleShape(c.obstacle), X, c.obstacle_first);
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
                              << (c.obstacle_first ? " first" : "") << ", arm " << str(c.a)
                              << "-" << str(c.b) << " r=" << c.r << "): " << describe(g, x);
  }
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

// One random case: the arm piece (a capsule a-b in its frame L, a sphere when a == b) goes to a
// random pose, a random joint frame turned by a random angle about its z axis; the obstacle is
// then turned randomly and placed so that the piece's midpoint lands at `mid_O` in the obstacle
// frame.
struct RandomCase {
  ObstacleModel obstacle;
  Vector3d a_L, b_L;
  double r = 0;
  ArmGeometry geometry = ArmGeometry::kCapsules;
  Vector3d mid_O = Vector3d::Zero();
  bool obstacle_first = false;  // the obstacle as signedDistance's shape a
};

using CoreFn = std::function<CoreSd(const Vector3d& a_O, const Vector3d& b_O)>;

// Measures one random case and adds it to `sweep`, unless `keep` rejects its expected result
// (returns whether it was kept).
bool runRandomCase(const RandomCase& c, const CoreFn& core,
                   const std::function<double(const Vector3d&)>& obstacle_sd_O, Rng* rng,
                   Sweep* sweep, const std::function<bool(const CoreSd&)>& keep = nullptr) {
  const Isometry3d X_W_J = rng->pose(1.0);
  const double q = rng->uniform(-std::numbers::pi, std::numbers::pi);
  const Isometry3d X_W_L = X_W_J * Eigen::AngleAxisd(q, Vector3d::UnitZ());
  const Vector3d a_W = X_W_L * c.a_L, b_W = X_W_L * c.b_L;
  Isometry3d X_W_O = Isometry3d::Identity();
  X_W_O.linear() = rng->rotation();
  X_W_O.translation() = 0.5 * (a_W + b_W) - X_W_O.linear() * c.mid_O;

  const Isometry3d X_O_W = X_W_O.inverse();
  const Vector3d a_O = X_O_W * a_W, b_O = X_O_W * b_W;
  const CoreSd expected_core = core(a_O, b_O);
  if (keep && !keep(expected_core)) return false;
  const Expected x = fromCore(expected_core, c.r, X_W_O);
  const GeometryDistance g = measure(armPiece(a_W, b_W, c.r, c.geometry),
                                     *makeObstacleShape(c.obstacle), X_W_O, c.obstacle_first);
  const Errors err = compare(
      g, x, [&](const Vector3d& p) { return obstacle_sd_O(X_O_W * p); },
      [&](const Vector3d& p) { return (p - closestOnSegment(p, a_W, b_W)).norm() - c.r; });
  sweep->add(err, [&] {
    std::ostringstream s;
    s.precision(12);
    s << toString(c.obstacle.shape) << (c.obstacle_first ? " (first)" : "")
      << " h=" << str(c.obstacle.half_extents) << " R=" << c.obstacle.radius
      << " L=" << c.obstacle.length << " margin=" << c.obstacle.margin << "; arm "
      << (c.geometry == ArmGeometry::kPoints ? "point " : "capsule ") << str(a_O) << "-"
      << str(b_O) << " (obstacle frame) r=" << c.r << "; " << describe(g, x);
    return s.str();
  });
  return true;
}

// A random arm piece: a sphere (as a zero-length capsule or a sphere shape) or a capsule.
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

TEST(SignedDistance, SphereBoxHandCases) {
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

TEST(SignedDistance, SphereBoxRandomOutsideAndInside) {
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

TEST(SignedDistance, SphereBoxRandomCentreInside) {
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

TEST(SignedDistance, CapsuleBoxHandCases) {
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

TEST(SignedDistance, CapsuleBoxRandomOutsideAndInside) { capsuleBoxSweep(11, false, false, 1200); }
TEST(SignedDistance, CapsuleBoxRandomCoreInside) { capsuleBoxSweep(12, true, false, 500); }
TEST(SignedDistance, CapsuleBoxHullRandom) { capsuleBoxSweep(13, false, true, 800); }

// ---------------------------------------------------------------------------------------------
// Sphere - hull.

TEST(SignedDistance, SphereBoxHullMatchesBox) {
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

TEST(SignedDistance, SphereTetrahedronHandCases) {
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

TEST(SignedDistance, SphereTetrahedronRandom) {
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
TEST(SignedDistance, SphereHullOf2000PointsOnASphere) {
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
  const auto hull = makeObstacleShape(hullObstacle(v, 0, X_W_O));
  Rng rng(23);
  // places a sphere of radius r at c_O in the obstacle frame and measures
  auto measure_at = [&](const Vector3d& c_O) {
    const Vector3d c_W = X_W_O * c_O;
    return measure(armPiece(c_W, c_W, r, ArmGeometry::kPoints), *hull, X_W_O);
  };

  // exact: on the normal through a facet at its foot point
  int exact = 0;
  for (int k = 0; k < 40; ++k) {
    const Facet& f = facets[static_cast<std::size_t>(rng.uniform(0, 1) * (facets.size() - 1))];
    const Vector3d foot = f.d * f.n;
    ASSERT_TRUE(inFacet(f, foot));
    const double gap = rng.uniform(-0.5 * r, 0.2);
    const GeometryDistance g = measure_at(foot + (gap + r) * f.n);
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
    const GeometryDistance g = measure_at(c_O);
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

TEST(SignedDistance, CapsuleCapsuleHandCases) {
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

TEST(SignedDistance, CapsuleCapsuleRandom) {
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

TEST(SignedDistance, SphereSphereAndSphereCapsule) {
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

TEST(SignedDistance, SphereCylinderHandCases) {
  const ObstacleModel cyl = cylinderObstacle(0.1, 0.4, kObstaclePose);  // z in [-0.2, 0.2]
  const double r = 0.04;
  for (const auto& [g, cylinder_first] : {std::pair{ArmGeometry::kCapsules, false},
                                          std::pair{ArmGeometry::kPoints, false},
                                          std::pair{ArmGeometry::kCapsules, true},
                                          std::pair{ArmGeometry::kPoints, true}}) {
    SCOPED_TRACE(g == ArmGeometry::kPoints ? "points" : "capsules");
    SCOPED_TRACE(cylinder_first ? "the cylinder first" : "the arm first");
    auto run = [&](const Vector3d& c, const CoreSd& core) {
      expectHand({cyl, c, c, r, g, cylinder_first}, core);
    };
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

// A sphere centre deep inside a cylinder, off its axis, noted once as a case where the
// penetration might run long (R 0.265674, the point below; its height recorded as 0.216368 and
// read here both as the length and as the half length): the closed form's depth, normal and
// witnesses, as a collision point and as a capsule's end, the cylinder as either shape.
TEST(SignedDistance, SphereCentreDeepInsideACylinderOffItsAxis) {
  const double R = 0.265674;
  const Vector3d c(-0.158571, -0.1318, 0.0731398);
  for (const double L : {0.216368, 2 * 0.216368}) {
    SCOPED_TRACE("length " + std::to_string(L));
    const ObstacleModel cyl = cylinderObstacle(R, L, kObstaclePose);
    for (const ArmGeometry g : {ArmGeometry::kCapsules, ArmGeometry::kPoints}) {
      for (const bool cylinder_first : {false, true}) {
        expectHand({cyl, c, c, 0.02, g, cylinder_first}, fromPoint(c, pointCylinder(c, R, 0.5 * L)));
      }
    }
  }
}

TEST(SignedDistance, SphereCylinderRandomOutsideAndInside) {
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

TEST(SignedDistance, CapsuleCylinderHandCases) {
  const ObstacleModel cyl = cylinderObstacle(0.1, 0.4, kObstaclePose);  // z in [-0.2, 0.2]
  const double r = 0.03;
  for (bool cylinder_first : {false, true}) {
    SCOPED_TRACE(cylinder_first ? "the cylinder first" : "the arm first");
    auto run = [&](const Vector3d& a, const Vector3d& b, const CoreSd& core) {
      expectHand({cyl, a, b, r, ArmGeometry::kCapsules, cylinder_first}, core);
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
      run(rim + 0.08 * out - 0.1 * along, rim + 0.08 * out + 0.12 * along,
          handCore(0.08, out, rim));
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
}

TEST(SignedDistance, CapsuleCylinderRandomApart) {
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
// Either shape first.

// The obstacle as shape a and the arm piece as shape b: the same results, swapped back, for
// every obstacle kind against spheres and capsules, apart and overlapping (cylinders take a
// branch of their own then: the closed form with the piece first, and the result swapped).
TEST(SignedDistance, ObstacleFirstRandom) {
  const Polytope P = tetrahedron();
  Rng rng(61);
  Sweep sweep("obstacle first");
  int kept = 0;
  for (int i = 0; i < 1500; ++i) {
    RandomCase c;
    c.obstacle_first = true;
    CoreFn core;
    const Polytope* hull = nullptr;
    std::function<bool(const CoreSd&)> keep;
    const int kind = i % 5;
    const bool sphere = kind == 4 || rng.coin();  // no closed form for a segment and a hull
    randomPiece(&rng, sphere, 0.5, &c);
    if (kind == 0) {
      const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
      c.obstacle = boxObstacle(h);
      c.mid_O = rng.inBox(h + Vector3d::Constant(0.25));
      core = [h, sphere](const Vector3d& a, const Vector3d& b) {
        return sphere ? fromPoint(a, pointBox(a, h)) : segmentBox(a, b, h);
      };
    } else if (kind == 1 || kind == 2) {
      const double R = rng.uniform(0.01, 0.2), L = kind == 2 ? rng.uniform(0, 0.5) : 0.0;
      c.obstacle = kind == 2 ? capsuleObstacle(R, L) : sphereObstacle(R);
      c.mid_O = rng.inBox(Vector3d(R + 0.2, R + 0.2, 0.5 * L + R + 0.2));
      core = [R, L](const Vector3d& a, const Vector3d& b) {
        return a == b && L == 0 ? fromPoint(a, pointSphere(a, R))
                                : segmentCapsule(a, b, R, 0.5 * L);
      };
    } else if (kind == 3) {
      const double R = rng.uniform(0.03, 0.3), L = rng.uniform(0.05, 0.8);
      c.obstacle = cylinderObstacle(R, L);
      c.mid_O = rng.inBox(Vector3d(R + 0.2, R + 0.2, 0.5 * L + 0.2));
      core = [R, L, sphere](const Vector3d& a, const Vector3d& b) {
        return sphere ? fromPoint(a, pointCylinder(a, R, 0.5 * L))
                      : segmentCylinderApart(a, b, R, 0.5 * L);
      };
      // the closed form of a segment covers it apart only
      if (!sphere) keep = [](const CoreSd& e) { return e.sd > 1e-9; };
    } else {
      c.obstacle = hullObstacle(P.vertices);
      c.mid_O = Vector3d(0.05, 0.05, 0.02) + rng.inBox(Vector3d::Constant(0.3));
      core = [&P](const Vector3d& a, const Vector3d&) { return fromPoint(a, pointPolytope(a, P)); };
      hull = &P;
    }
    kept += runRandomCase(c, core, obstacleSdInFrame(c.obstacle, hull), &rng, &sweep, keep);
  }
  EXPECT_GT(kept, 1300);
  sweep.expectWithin(kTol);
}

}  // namespace
}  // namespace glissade
