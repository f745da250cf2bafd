#include "gjk.h"

#include <cmath>

namespace glissade {

CoreDistance gjk(const Cores& cores, const btVector3& shift, const btVector3& guess,
                 Simplex* last) {
  const double scale = cores.size();
  const double touching2 = 1e-26 * scale * scale;  // |v| under 1e-13 sizes
  Simplex s;
  s.v[0] = cores.support(guess.length2() > 0 ? -guess : btVector3(-1, 0, 0), shift);
  s.n = 1;
  s.closest = s.v[0].w;
  btVector3 v = s.closest;
  CoreDistance out;
  for (int iteration = 0; iteration < 256; ++iteration) {
    const double vv = v.length2();
    if (vv <= touching2) break;
    const Vertex w = cores.support(-v, shift);
    // |v| - v.w / |v| bounds the error of |v|
    const double gap = vv - v.dot(w.w);
    if (gap <= 1e-14 * vv + 1e-15 * std::sqrt(vv) * scale) break;
    bool repeated = false;
    for (int i = 0; i < s.n; ++i) repeated |= (w.w - s.v[i].w).length2() <= 1e-30 * scale * scale;
    if (repeated) break;
    const Simplex previous = s;
    s.v[s.n++] = w;
    if (!reduceSimplex(&s)) {  // the origin is inside the tetrahedron: they overlap
      if (last) *last = s;
      return out;
    }
    if (s.closest.length2() >= vv) {  // no progress left within rounding
      s = previous;
      break;
    }
    v = s.closest;
  }
  // touching counts as overlapping
  const double d = v.length();
  if (d * d <= touching2) {
    if (last) *last = s;
    return out;
  }
  // the witnesses from the weights of the simplex that carries the nearest point
  out.valid = true;
  out.distance = d;
  out.n = v / d;
  for (int i = 0; i < s.n; ++i) {
    out.a += s.v[i].a * s.weight[i];
    out.b += s.v[i].b * s.weight[i];
  }
  return out;
}

}  // namespace glissade
