// Closed-form signed distances, independent of Bullet, that the geometry tests hold the
// algorithms to: points and segments against boxes, spheres, cylinders, capsules and convex
// polytopes, in the obstacle's own frame, with the nearest points and the normal.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace glissade::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// What the signed distances must match these closed forms to: on distances and witness points
// [m] and on normals [-].
inline constexpr double kTol = 1e-6;

// Signed distance of a point to a convex shape, with the nearest boundary point q and the
// outward normal n there. `ambiguity`: how much farther the next nearest feature is (the normal
// and q are unique when it is clearly positive); infinite outside, where q is always unique.
struct PointSd {
  double sd = 0;
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double ambiguity = kInf;
};

// Box [-h, h]: clamping outside; inside, the nearest face.
inline PointSd pointBox(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  PointSd r;
  const Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
  const Eigen::Vector3d d = p - q;
  if (d.norm() > 0) {
    r.sd = d.norm();
    r.q = q;
    r.n = d / r.sd;
    return r;
  }
  const Eigen::Vector3d face = h - p.cwiseAbs();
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
  r.n = s * Eigen::Vector3d::Unit(k);
  r.ambiguity = std::min(second - face[k], 2 * std::abs(p[k]));  // next face, or the opposite one
  return r;
}

// Cylinder of radius R about z, z in [-H, H].
inline PointSd pointCylinder(const Eigen::Vector3d& p, double R, double H) {
  PointSd r;
  const double rho = std::hypot(p.x(), p.y());
  const Eigen::Vector3d u =
      rho > 0 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0) : Eigen::Vector3d::UnitX();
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
    r.n = s * Eigen::Vector3d::UnitZ();
    r.ambiguity = std::min(dr - dz, 2 * std::abs(p.z()));
  }
  return r;
}

// Sphere of radius R at the origin.
inline PointSd pointSphere(const Eigen::Vector3d& p, double R) {
  PointSd r;
  const double rho = p.norm();
  r.n = rho > 0 ? Eigen::Vector3d(p / rho) : Eigen::Vector3d::UnitZ();
  r.sd = rho - R;
  r.q = R * r.n;
  r.ambiguity = rho;
  return r;
}

// The point of segment ab nearest p.
inline Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
inline Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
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
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  std::vector<Eigen::Vector3d> normals;  // outward
  std::vector<double> offsets;           // plane: n.x = offset
};

// The polytope of `vertices` with the triangles `faces` (indices into them).
inline Polytope makePolytope(const std::vector<Eigen::Vector3d>& vertices,
                             const std::vector<std::array<int, 3>>& faces) {
  Polytope P;
  P.vertices = vertices;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : vertices) centroid += v / vertices.size();
  for (const auto& f : faces) {
    const std::array<Eigen::Vector3d, 3> t{vertices[f[0]], vertices[f[1]], vertices[f[2]]};
    Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    if (n.dot(t[0] - centroid) < 0) n = -n;
    P.triangles.push_back(t);
    P.normals.push_back(n);
    P.offsets.push_back(n.dot(t[0]));
  }
  return P;
}

// Outside: the nearest point over all triangles; inside: the nearest face plane.
inline PointSd pointPolytope(const Eigen::Vector3d& p, const Polytope& P) {
  PointSd r;
  double max_plane = -kInf;
  for (std::size_t i = 0; i < P.normals.size(); ++i) {
    max_plane = std::max(max_plane, P.normals[i].dot(p) - P.offsets[i]);
  }
  if (max_plane > 0) {
    double best = kInf;
    for (const auto& t : P.triangles) {
      const Eigen::Vector3d q = closestOnTriangle(p, t[0], t[1], t[2]);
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
  Eigen::Vector3d c1, c2;
  double dist = kInf;
};

inline SegSeg closestSegSeg(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                            const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  SegSeg best;
  auto consider = [&](const Eigen::Vector3d& c1, const Eigen::Vector3d& c2) {
    const double d = (c1 - c2).norm();
    if (d < best.dist) best = {c1, c2, d};
  };
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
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
  Eigen::Vector3d p_core = Eigen::Vector3d::Zero();  // nearest point of the arm core
  Eigen::Vector3d q = Eigen::Vector3d::Zero();       // witness on the obstacle
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();      // from the obstacle to the arm
  double ambiguity = kInf;                           // of the normal, as in PointSd
  bool witness_unique = true;
  Eigen::Vector3d normal_axis =
      Eigen::Vector3d::Zero();  // nonzero: the normal is +-this (crossing segments)
};

// A point core's result from the point's signed distance.
inline CoreSd fromPoint(const Eigen::Vector3d& p, const PointSd& s) {
  CoreSd c;
  c.sd = s.sd;
  c.p_core = p;
  c.q = s.q;
  c.n = s.n;
  c.ambiguity = s.ambiguity;
  return c;
}

// A segment against the box [-h, h].
inline CoreSd segmentBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& h) {
  const Eigen::Vector3d s = b - a;
  // Overlap: the Minkowski difference (segment - box) is a zonotope whose facet normals are the
  // cross products of its generators (the box axes and the segment): the depth is the least
  // support value over them.
  std::vector<Eigen::Vector3d> normals = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                          Eigen::Vector3d::UnitZ()};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d c = Eigen::Vector3d::Unit(k).cross(s);
    if (c.norm() <= 1e-9 * s.norm()) continue;
    const Eigen::Vector3d m = c.normalized();
    bool duplicate = false;
    for (const Eigen::Vector3d& other : normals) duplicate |= std::abs(other.dot(m)) > 1 - 1e-12;
    if (!duplicate) normals.push_back(m);
  }
  double best = kInf, second = kInf;
  Eigen::Vector3d m_best = Eigen::Vector3d::UnitZ();
  for (const Eigen::Vector3d& m0 : normals) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d m = sign * m0;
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
  auto consider = [&](const Eigen::Vector3d& p_arm, const Eigen::Vector3d& p_box) {
    const double d = (p_arm - p_box).norm();
    if (d < dist) {
      dist = d;
      c.p_core = p_arm;
      c.q = p_box;
    }
  };
  for (const Eigen::Vector3d& end : {a, b}) consider(end, pointBox(end, h).q);
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (double si : {-1.0, 1.0}) {
      for (double sj : {-1.0, 1.0}) {
        Eigen::Vector3d e0 = Eigen::Vector3d::Zero();
        e0[i] = si * h[i];
        e0[j] = sj * h[j];
        Eigen::Vector3d e1 = e0;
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
inline CoreSd segmentCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double R,
                             double H) {
  const Eigen::Vector3d A(0, 0, -H), B(0, 0, H);
  const SegSeg ss = closestSegSeg(a, b, A, B);
  CoreSd c;
  c.p_core = ss.c1;
  if (ss.dist > 1e-12) {
    c.n = (ss.c1 - ss.c2) / ss.dist;
    c.sd = ss.dist - R;
    const Eigen::Vector3d s = b - a;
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

}  // namespace glissade::testing
