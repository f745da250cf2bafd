#include "cylinder_distance.h"

#include <algorithm>
#include <cmath>

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

namespace glissade {

bool cylinderOf(const btConvexShape& shape, const btTransform& X, Cylinder* c) {
  if (shape.getShapeType() != CYLINDER_SHAPE_PROXYTYPE) return false;
  const auto& cylinder = static_cast<const btCylinderShape&>(shape);
  const btVector3 h = cylinder.getHalfExtentsWithoutMargin();
  c->X = X;
  c->axis = cylinder.getUpAxis();
  c->radius = h[c->axis == 0 ? 1 : 0];
  c->half_height = h[c->axis];
  return true;
}

double pointCylinder(const Cylinder& c, const btVector3& p, btVector3* q, btVector3* n) {
  const int u = c.axis, i = (u + 1) % 3, j = (u + 2) % 3;
  const double rho = std::hypot(p[i], p[j]);
  btVector3 radial(0, 0, 0);
  if (rho > 0) {
    radial[i] = p[i] / rho;
    radial[j] = p[j] / rho;
  } else {
    radial[i] = 1;
  }
  const double z = p[u];
  // outside: the nearest point of the solid, clamped radially and axially
  if (rho > c.radius || std::abs(z) > c.half_height) {
    *q = radial * std::min(rho, c.radius);
    (*q)[u] = std::clamp(z, -c.half_height, c.half_height);
    const double d = (p - *q).length();
    *n = (p - *q) / d;
    return d;
  }
  // inside: out through the side or through the nearer cap, whichever is nearer
  const double dr = c.radius - rho, dz = c.half_height - std::abs(z);
  if (dr < dz) {
    *q = p + radial * dr;
    *n = radial;
    return -dr;
  }
  *q = p;
  (*q)[u] = z >= 0 ? c.half_height : -c.half_height;
  *n = btVector3(0, 0, 0);
  (*n)[u] = z >= 0 ? 1 : -1;
  return -dz;
}

CoreDistance segmentCylinder(const Cylinder& c, const btVector3& a_W, const btVector3& b_W,
                             bool overlap_ok) {
  // in the cylinder's frame, s in [0, 1] along a + s d
  const btVector3 a = c.X.invXform(a_W), d = c.X.invXform(b_W) - a;
  btVector3 q, n;
  auto slope = [&](double s) {
    pointCylinder(c, a + d * s, &q, &n);
    return n.dot(d);
  };
  // the slope's root, bracketed, by the Illinois variant of regula falsi
  double s = 0;
  double g_lo = d.length2() > 0 ? slope(0) : 0;
  if (g_lo < 0) {
    double g_hi = slope(1);
    if (g_hi <= 0) {
      s = 1;
    } else {
      double lo = 0, hi = 1;
      int side = 0;
      const double tolerance = 1e-14 * d.length();
      for (int i = 0; i < 100 && hi - lo > 1e-16; ++i) {
        s = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        if (!(s > lo && s < hi)) s = 0.5 * (lo + hi);
        const double g = slope(s);
        if (std::abs(g) <= tolerance) break;
        if (g < 0) {
          lo = s, g_lo = g;
          if (side < 0) g_hi *= 0.5;
          side = -1;
        } else {
          hi = s, g_hi = g;
          if (side > 0) g_lo *= 0.5;
          side = 1;
        }
      }
    }
  }
  // the nearest (or deepest) point, back in world coordinates
  const btVector3 p = a + d * s;
  const double sd = pointCylinder(c, p, &q, &n);
  CoreDistance out;
  if (sd <= 0 && !overlap_ok) return out;
  out.valid = true;
  out.distance = sd;
  out.a = c.X(p);
  out.b = c.X(q);
  out.n = c.X.getBasis() * n;
  return out;
}

}  // namespace glissade
