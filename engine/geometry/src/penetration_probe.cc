#include "penetration_probe.h"

#include <algorithm>
#include <cmath>

namespace glissade {
namespace {

// One measurement: A translated by t along n, against B.
struct Probe {
  double t = 0;
  btVector3 n{0, 0, 1};  // the unit direction probed
  CoreDistance d;        // of A + t n and B
  double lowerBound() const { return d.distance - t; }  // <= sd(A, B), equal at the optimal n
};

// Measures A + t n against B.
Probe probe(const SeparatedDistance& apart, double t, const btVector3& n) {
  Probe p;
  p.t = t;
  p.n = n;
  p.d = apart(n * t, n);
  return p;
}

// The residual nu - n of a probe (nu: the normal found), in a tangent basis of the probed n.
double residual(const Probe& p, const btVector3& e1, const btVector3& e2, double r[2]) {
  r[0] = (p.d.n - p.n).dot(e1);
  r[1] = (p.d.n - p.n).dot(e2);
  return std::hypot(r[0], r[1]);
}

// A unit basis e1, e2 of the plane normal to unit n.
void tangentBasis(const btVector3& n, btVector3* e1, btVector3* e2) {
  btVector3 a(0, 0, 0), b(0, 0, 0);
  btPlaneSpace1(n, a, b);
  *e1 = a.normalized();
  *e2 = n.cross(*e1);
}

// Newton's method on the residual at a fixed t, from `best`.
void ascend(const SeparatedDistance& apart, double size, Probe* best_in) {
  Probe& best = *best_in;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const btVector3 n = best.n;
    btVector3 e1, e2;
    tangentBasis(n, &e1, &e2);
    double r0[2];
    const double r0_norm = residual(best, e1, e2, r0);
    if (r0_norm <= 1e-14) break;
    // the Jacobian of the residual in the tangent coordinates, by differences
    const double h = std::clamp(r0_norm, 1e-8, 1e-4);
    double J[2][2];
    bool ok = true;
    const btVector3 dirs[2] = {e1, e2};
    for (int j = 0; j < 2 && ok; ++j) {
      const Probe q = probe(apart, best.t, (n + dirs[j] * h).normalized());
      ok = q.d.valid;
      double r[2];
      residual(q, e1, e2, r);  // in the same basis
      J[0][j] = (r[0] - r0[0]) / h;
      J[1][j] = (r[1] - r0[1]) / h;
    }
    // the Newton step, then the fixed-point step n <- nu if that does not help
    double steps[2][2] = {{r0[0], r0[1]}, {r0[0], r0[1]}};
    const double det = ok ? J[0][0] * J[1][1] - J[0][1] * J[1][0] : 0.0;
    if (std::abs(det) > 1e-12) {
      steps[0][0] = -(J[1][1] * r0[0] - J[0][1] * r0[1]) / det;
      steps[0][1] = -(-J[1][0] * r0[0] + J[0][0] * r0[1]) / det;
    }
    bool improved = false;
    for (const auto& x0 : steps) {
      double x[2] = {x0[0], x0[1]};
      const double length = std::hypot(x[0], x[1]);
      if (length > 0.3) x[0] *= 0.3 / length, x[1] *= 0.3 / length;
      for (double scale = 1; scale > 1e-3 && !improved; scale *= 0.5) {
        const btVector3 m = (n + e1 * (scale * x[0]) + e2 * (scale * x[1])).normalized();
        const Probe q = probe(apart, best.t, m);
        if (!q.d.valid) continue;
        btVector3 f1, f2;
        tangentBasis(m, &f1, &f2);
        double r[2];
        if (residual(q, f1, f2, r) < r0_norm || q.lowerBound() > best.lowerBound() + 1e-15 * size) {
          best = q;
          improved = true;
        }
      }
      if (improved) break;
    }
    if (!improved) break;
  }
}

// The translation along unit n after which the cores are apart: -min over A - B of n.x (so that
// sd(A, B) >= -overlap(n), the separating axis bound).
double overlap(const Cores& cores, const btVector3& n) {
  return -n.dot(cores.support(-n, btVector3(0, 0, 0)).w);
}

}  // namespace

CoreDistance probePenetration(const Cores& cores, const SeparatedDistance& apart,
                              const btVector3* guesses, int count) {
  // start from the guess with the least overlap, t just past it
  const double size = cores.size();
  const double gap = 1e-3 * size;
  btVector3 n(0, 0, 1);
  double least = BT_LARGE_FLOAT;
  for (int i = 0; i < count; ++i) {
    if (!(guesses[i].length2() > 0)) continue;
    const btVector3 m = guesses[i].normalized();
    const double o = overlap(cores, m);
    if (o < least) least = o, n = m;
  }
  if (least == BT_LARGE_FLOAT) return {};
  Probe best = probe(apart, std::max(least, 0.0) + gap, n);
  if (!best.d.valid) return {};
  ascend(apart, size, &best);
  // once more from just past the penetration found
  const double t = std::max(-best.lowerBound(), 0.0) + gap;
  if (t < best.t - 0.5 * gap) {
    Probe closer = probe(apart, t, best.n);
    if (closer.d.valid) {
      ascend(apart, size, &closer);
      if (closer.lowerBound() >= best.lowerBound() - 1e-15 * size) best = closer;
    }
  }
  // the witness on A moves back by the translation
  CoreDistance out;
  out.valid = true;
  out.distance = best.lowerBound();
  out.n = best.d.n;
  out.b = best.d.b;
  out.a = best.d.a - best.n * best.t;
  return out;
}

}  // namespace glissade
