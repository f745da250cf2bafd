#include "simplex.h"

#include <algorithm>
#include <cmath>

namespace glissade {

btVector3 segmentWeights(const btVector3& p, const btVector3& q, double* wp, double* wq) {
  const btVector3 pq = q - p;
  const double l2 = pq.length2();
  const double t = l2 > 0 ? std::clamp(-p.dot(pq) / l2, 0.0, 1.0) : 0.0;
  *wp = 1 - t;
  *wq = t;
  return p + pq * t;
}

btVector3 triangleWeights(const btVector3& a, const btVector3& b, const btVector3& c,
                          double w[3]) {
  // the projection on the plane, if the triangle is not flat and it lies inside
  const btVector3 n = (b - a).cross(c - a);
  const double n2 = n.length2();
  const double scale2 = std::max({(b - a).length2(), (c - a).length2(), (c - b).length2()});
  if (n2 > 1e-24 * scale2 * scale2) {
    const btVector3 p = n * (a.dot(n) / n2);
    const int k = n.absolute().maxAxis(), i = (k + 1) % 3, j = (k + 2) % 3;
    auto area = [i, j](const btVector3& u, const btVector3& v, const btVector3& x) {
      return (v[i] - u[i]) * (x[j] - u[j]) - (v[j] - u[j]) * (x[i] - u[i]);
    };
    const double total = area(a, b, c);
    const double la = area(p, b, c), lb = area(a, p, c), lc = area(a, b, p);
    if (la * total >= 0 && lb * total >= 0 && lc * total >= 0) {
      const double sum = la + lb + lc;
      w[0] = la / sum, w[1] = lb / sum, w[2] = lc / sum;
      return p;
    }
  }
  // else the nearest point of the edges
  double best = BT_LARGE_FLOAT;
  btVector3 closest(0, 0, 0);
  const btVector3* q[3] = {&a, &b, &c};
  for (int e = 0; e < 3; ++e) {
    const int f = (e + 1) % 3;
    double we, wf;
    const btVector3 x = segmentWeights(*q[e], *q[f], &we, &wf);
    if (x.length2() < best) {
      best = x.length2();
      closest = x;
      w[0] = w[1] = w[2] = 0;
      w[e] = we;
      w[f] = wf;
    }
  }
  return closest;
}

bool reduceSimplex(Simplex* s) {
  double w[4] = {0, 0, 0, 0};
  btVector3 closest = s->v[0].w;
  if (s->n == 1) {
    w[0] = 1;
  } else if (s->n == 2) {
    closest = segmentWeights(s->v[0].w, s->v[1].w, &w[0], &w[1]);
  } else if (s->n == 3) {
    closest = triangleWeights(s->v[0].w, s->v[1].w, s->v[2].w, w);
  } else {
    // a tetrahedron: the nearest point of the faces the origin sees
    static constexpr int kFace[4][4] = {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}};
    double best = BT_LARGE_FLOAT;
    bool outside_any = false;
    for (const auto& f : kFace) {
      const btVector3& p0 = s->v[f[0]].w;
      const btVector3& p1 = s->v[f[1]].w;
      const btVector3& p2 = s->v[f[2]].w;
      const btVector3& q = s->v[f[3]].w;  // the vertex opposite the face
      const btVector3 normal = (p1 - p0).cross(p2 - p0);
      const double side_q = (q - p0).dot(normal);
      const double side_o = -p0.dot(normal);
      const bool flat = std::abs(side_q) <= 1e-12 * normal.length() * (q - p0).length();
      if (!flat && side_o * side_q > 0) continue;  // the origin is on the tetrahedron's side
      outside_any = true;
      double fw[3];
      const btVector3 x = triangleWeights(p0, p1, p2, fw);
      if (x.length2() < best) {
        best = x.length2();
        closest = x;
        w[f[0]] = fw[0], w[f[1]] = fw[1], w[f[2]] = fw[2], w[f[3]] = 0;
      }
    }
    if (!outside_any) return false;
  }
  // keep the vertices that carry the nearest point
  int k = 0;
  for (int i = 0; i < s->n; ++i) {
    if (w[i] > 0) {
      s->v[k] = s->v[i];
      s->weight[k] = w[i];
      ++k;
    }
  }
  s->n = k;
  s->closest = closest;
  return true;
}

}  // namespace glissade
