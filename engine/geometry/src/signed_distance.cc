#include "signed_distance.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

// Why btGjkPairDetector + btGjkEpaPenetrationDepthSolver are not used alone: they are off by far
// more than 1e-6 (measured in tests/engine/collision_world_test.cc):
// - its GJK stops early: btVoronoiSimplexSolver takes a tetrahedron with a triple product
//   under 1e-8 m^3 for degenerate and a support point within 1e-6 m of a vertex for a repeat,
//   so on hulls with coplanar vertices it ends on a wrong simplex (1e-5 m, 1e-3 in the normal);
// - its EPA works on the shapes grown by their margins (a sphere's or capsule's radius makes the
//   Minkowski difference curved) with at most 128 vertices: penetrations of a sphere in a
//   cylinder, of concentric spheres or deep in a many-sided hull are off by up to 5e-3 m;
// - after EPA it may flip the normal without moving the witness points (crossing capsules);
// - a cylinder offers only rim points as support points, so GJK creeps towards a point of its
//   side and stops with a normal off by 1e-5 when the distance is small.
// Every shape here is a core (its support mapping without margin: point, segment, box, hull,
// cylinder) grown by a ball of its margin, and the signed distance of two such shapes is exactly
// that of their cores minus both margins, with the same normal. So the cores are measured:
// - apart: GJK with a robust closest-point sub-algorithm, to a relative duality gap of 1e-14;
// - overlapping: EPA without a vertex limit (exact for polytopes: boxes, hulls, segments);
// - where EPA cannot or need not be exact (the Minkowski difference is flat, as for crossing
//   segments, or curved): for any unit n and t >= 0, sd(A + t n, B) <= sd(A, B) + t, with
//   equality at the optimal normal, so the signed distance is the maximum over n of the
//   separated distance sd(A + t n, B) - t, found by Newton's method on the unit sphere;
// - a point or segment against a cylinder in closed form (a point) or by a root search on the
//   slope of the convex distance along the segment, the cylinder's side being where GJK creeps.
// Bullet's own result (GJK + EPA) seeds the penetration searches where EPA cannot finish them.

namespace glissade {
namespace {

// Keeps the single closest-point report of btGjkPairDetector.
struct ClosestResult : public btDiscreteCollisionDetectorInterface::Result {
  btVector3 normal_on_b{0, 0, 1};
  btVector3 point_on_b{0, 0, 0};
  btScalar depth = 0;
  bool has = false;

  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3& normal, const btVector3& point, btScalar depth_in) override {
    normal_on_b = normal;
    point_on_b = point;
    depth = depth_in;
    has = true;
  }
};

// The signed distance between two cores, A translated by some shift.
struct CoreDistance {
  bool valid = false;  // GJK: the cores are apart; others: a result was found
  double distance = 0;
  btVector3 a{0, 0, 0}, b{0, 0, 0};  // witness points on (the translated) A and on B
  btVector3 n{0, 0, 1};              // unit, from B to A
};

// ---------------------------------------------------------------------------------------------
// Support mappings of the cores and the GJK distance.

// A point of the Minkowski difference of the cores, w = a - b, with the points it comes from.
struct Vertex {
  btVector3 w, a, b;
};

// The cores of two shapes (their support mappings without margin).
class Cores {
 public:
  Cores(const btConvexShape& a, const btTransform& X_a, const btConvexShape& b,
        const btTransform& X_b)
      : a_(a), b_(b), X_a_(X_a), X_b_(X_b) {
    btVector3 c;
    btScalar ra = 0, rb = 0;
    a.getBoundingSphere(c, ra);
    b.getBoundingSphere(c, rb);
    size_ = std::max<double>(ra + rb, 1e-9);
  }

  // The point of (A + shift) - B farthest along `dir` (nonzero). The direction is normalised:
  // some shapes (btCapsuleShape) replace directions shorter than 0.01 by the x axis.
  Vertex support(const btVector3& dir, const btVector3& shift) const {
    const btVector3 u = dir / dir.length();
    const btVector3 pa = X_a_(a_.localGetSupportingVertexWithoutMargin(u * X_a_.getBasis())) + shift;
    const btVector3 pb = X_b_(b_.localGetSupportingVertexWithoutMargin(-u * X_b_.getBasis()));
    return {pa - pb, pa, pb};
  }
  // A length of the problem (the sum of the bounding radii), for relative tolerances.
  double size() const { return size_; }
  btVector3 centreDifference() const { return X_a_.getOrigin() - X_b_.getOrigin(); }

 private:
  const btConvexShape& a_;
  const btConvexShape& b_;
  const btTransform& X_a_;
  const btTransform& X_b_;
  double size_ = 1;
};

// Up to four vertices, the point of their hull nearest the origin and its barycentric weights
// (the point is kept as computed: summing the weighted vertices loses digits on thin simplices).
struct Simplex {
  Vertex v[4];
  double weight[4] = {1, 0, 0, 0};
  int n = 0;
  btVector3 closest{0, 0, 0};
};

// Weights of the point of segment pq nearest the origin; returns that point.
btVector3 segmentWeights(const btVector3& p, const btVector3& q, double* wp, double* wq) {
  const btVector3 pq = q - p;
  const double l2 = pq.length2();
  const double t = l2 > 0 ? std::clamp(-p.dot(pq) / l2, 0.0, 1.0) : 0.0;
  *wp = 1 - t;
  *wq = t;
  return p + pq * t;
}

// Weights of the point of triangle abc nearest the origin; returns that point. It is the
// origin's projection on the plane when the signed areas it makes with the edges (in the
// coordinate plane where the triangle is largest) all agree, else the nearest point of the
// edges. Signed areas stay accurate on the long thin triangles GJK builds on curved shapes,
// where Voronoi-region tests from dot products lose most digits (Montanari et al., "Improving
// the GJK algorithm for faster and more reliable distance queries", 2017).
btVector3 triangleWeights(const btVector3& a, const btVector3& b, const btVector3& c,
                          double w[3]) {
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

// Sets the point of the simplex's hull nearest the origin and keeps only the vertices that
// carry it. Returns false when the origin is inside a (non-flat) tetrahedron.
bool reduce(Simplex* s) {
  double w[4] = {0, 0, 0, 0};
  btVector3 closest = s->v[0].w;
  if (s->n == 1) {
    w[0] = 1;
  } else if (s->n == 2) {
    closest = segmentWeights(s->v[0].w, s->v[1].w, &w[0], &w[1]);
  } else if (s->n == 3) {
    closest = triangleWeights(s->v[0].w, s->v[1].w, s->v[2].w, w);
  } else {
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

// The distance between the cores, A translated by `shift`; `guess` is a direction from B to A.
// Invalid when they overlap or touch; `last` (if given) then holds the simplex about the origin.
CoreDistance gjk(const Cores& cores, const btVector3& shift, const btVector3& guess,
                 Simplex* last = nullptr) {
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
    if (!reduce(&s)) {  // the origin is inside the tetrahedron: they overlap
      if (last) *last = s;
      return out;
    }
    if (s.closest.length2() >= vv) {  // no progress left within rounding
      s = previous;
      break;
    }
    v = s.closest;
  }
  const double d = v.length();
  if (d * d <= touching2) {
    if (last) *last = s;
    return out;
  }
  out.valid = true;
  out.distance = d;
  out.n = v / d;
  for (int i = 0; i < s.n; ++i) {
    out.a += s.v[i].a * s.weight[i];
    out.b += s.v[i].b * s.weight[i];
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// EPA on the cores, without a vertex limit short of kMaxVertices.

struct EpaFace {
  int v[3];
  btVector3 n;  // outward unit normal
  double d;     // distance of its plane from the origin
  bool alive;
};

struct EpaBuffers {
  std::vector<Vertex> vertices;
  std::vector<EpaFace> faces;
  std::vector<std::pair<int, int>> edges;
};

// Buffers kept between calls, so that a tick allocates nothing once they have grown.
EpaBuffers& epaBuffers() {
  thread_local EpaBuffers buffers;
  return buffers;
}

constexpr int kMaxVertices = 2048;

// Extends a simplex about the origin (from GJK) to a tetrahedron; false if the Minkowski
// difference is flat (crossing segments, a point on a segment, concentric points).
bool blowUp(const Cores& cores, Simplex* s) {
  const double eps = 1e-10 * cores.size();
  const btVector3 axes[3] = {btVector3(1, 0, 0), btVector3(0, 1, 0), btVector3(0, 0, 1)};
  while (s->n < 4) {
    btVector3 dirs[6];
    int count = 0;
    if (s->n == 1) {
      for (const btVector3& e : axes) dirs[count++] = e;
    } else if (s->n == 2) {
      const btVector3 e = s->v[1].w - s->v[0].w;
      for (const btVector3& x : axes) {
        const btVector3 c = e.cross(x);
        if (c.length2() > 1e-12 * e.length2()) dirs[count++] = c;
      }
    } else {
      const btVector3 e1 = s->v[1].w - s->v[0].w, e2 = s->v[2].w - s->v[0].w;
      const btVector3 normal = e1.cross(e2);
      if (normal.length2() <= 1e-24 * e1.length2() * e2.length2()) {  // collinear: drop one
        s->n = 2;
        if (e2.length2() > e1.length2()) s->v[1] = s->v[2];
        continue;
      }
      dirs[count++] = normal;
    }
    double best = eps;
    Vertex chosen;
    for (int i = 0; i < count; ++i) {
      for (double sign : {1.0, -1.0}) {
        const Vertex w = cores.support(dirs[i] * sign, btVector3(0, 0, 0));
        // how far w lies off the simplex's affine hull
        double off;
        if (s->n == 1) {
          off = (w.w - s->v[0].w).length();
        } else if (s->n == 2) {
          const btVector3 e = (s->v[1].w - s->v[0].w).normalized();
          const btVector3 r = w.w - s->v[0].w;
          off = (r - e * r.dot(e)).length();
        } else {
          off = std::abs((w.w - s->v[0].w).dot(dirs[0].normalized()));
        }
        if (off > best) {
          best = off;
          chosen = w;
        }
      }
    }
    if (best <= eps) return false;
    s->v[s->n++] = chosen;
  }
  return true;
}

bool makeFace(const std::vector<Vertex>& v, int i, int j, int k, EpaFace* f) {
  const btVector3 n = (v[j].w - v[i].w).cross(v[k].w - v[i].w);
  const double len = n.length();
  if (!(len > 0)) return false;
  f->v[0] = i, f->v[1] = j, f->v[2] = k;
  f->n = n / len;
  f->d = f->n.dot(v[i].w);
  f->alive = true;
  return true;
}

// The penetration of the cores from a tetrahedron about the origin. `converged` tells whether
// the face found lies on the boundary (always for polytopes), or the vertex budget ran out.
CoreDistance epa(const Cores& cores, const Simplex& tetra, bool* converged) {
  *converged = false;
  EpaBuffers& buf = epaBuffers();
  std::vector<Vertex>& v = buf.vertices;
  std::vector<EpaFace>& faces = buf.faces;
  v.assign(tetra.v, tetra.v + 4);
  faces.clear();
  if ((v[1].w - v[0].w).cross(v[2].w - v[0].w).dot(v[3].w - v[0].w) > 0) std::swap(v[1], v[2]);
  static constexpr int kTetra[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for (const auto& t : kTetra) {
    EpaFace f;
    if (!makeFace(v, t[0], t[1], t[2], &f)) return {};
    faces.push_back(f);
  }
  const double scale = cores.size();
  const double tolerance = 1e-13 * scale;
  int best = -1;
  while (true) {
    best = -1;
    for (int i = 0; i < static_cast<int>(faces.size()); ++i) {
      if (faces[i].alive && (best < 0 || faces[i].d < faces[best].d)) best = i;
    }
    if (best < 0) return {};
    const EpaFace face = faces[best];
    const Vertex w = cores.support(face.n, btVector3(0, 0, 0));
    if (face.n.dot(w.w) - face.d <= tolerance) {
      *converged = true;
      break;
    }
    if (static_cast<int>(v.size()) >= kMaxVertices) break;
    const int m = static_cast<int>(v.size());
    v.push_back(w);
    // remove the faces the new point sees; their rim (edges not shared among them) is kept
    std::vector<std::pair<int, int>>& edges = buf.edges;
    edges.clear();
    for (EpaFace& f : faces) {
      if (!f.alive || f.n.dot(w.w - v[f.v[0]].w) <= 1e-15 * scale) continue;
      f.alive = false;
      for (int e = 0; e < 3; ++e) edges.emplace_back(f.v[e], f.v[(e + 1) % 3]);
    }
    const std::size_t face_count = faces.size();
    for (const auto& [i, j] : edges) {
      const bool shared = std::find(edges.begin(), edges.end(), std::make_pair(j, i)) != edges.end();
      if (shared) continue;
      EpaFace f;
      if (makeFace(v, i, j, m, &f)) faces.push_back(f);
    }
    if (faces.size() == face_count) break;  // nothing added: give up with the best face
    // drop dead faces now and then to keep the scans short
    if (faces.size() > 4 * static_cast<std::size_t>(kMaxVertices)) {
      faces.erase(std::remove_if(faces.begin(), faces.end(), [](const EpaFace& f) { return !f.alive; }),
                  faces.end());
    }
  }
  // the witnesses: the nearest point of the polytope's boundary, on the face that holds it
  // (several coplanar faces share the nearest distance on a polytope's facet)
  const EpaFace* face = &faces[best];
  double w[3];
  double nearest = BT_LARGE_FLOAT;
  for (const EpaFace& f : faces) {
    if (!f.alive || f.d > faces[best].d + tolerance) continue;
    double fw[3];
    const double d2 = triangleWeights(v[f.v[0]].w, v[f.v[1]].w, v[f.v[2]].w, fw).length2();
    if (d2 < nearest) {
      nearest = d2;
      face = &f;
      std::copy(fw, fw + 3, w);
    }
  }
  CoreDistance out;
  out.valid = true;
  out.distance = -face->d;
  out.n = -face->n;  // A leaves B against the face's outward normal
  for (int k = 0; k < 3; ++k) {
    out.a += v[face->v[k]].a * w[k];
    out.b += v[face->v[k]].b * w[k];
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Penetration as the maximum over n of the separated distance sd(A + t n, B) - t.

struct Probe {
  double t = 0;
  btVector3 n{0, 0, 1};  // the unit direction probed
  CoreDistance d;        // of A + t n and B
  double lowerBound() const { return d.distance - t; }  // <= sd(A, B), equal at the optimal n
};

// `apart(shift, guess)` is the distance of the cores with A translated by `shift`, valid only
// when they are apart.
template <typename Apart>
Probe probe(const Apart& apart, double t, const btVector3& n) {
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

void tangentBasis(const btVector3& n, btVector3* e1, btVector3* e2) {
  btVector3 a(0, 0, 0), b(0, 0, 0);
  btPlaneSpace1(n, a, b);
  *e1 = a.normalized();
  *e2 = n.cross(*e1);
}

// Newton's method on the residual at a fixed t, from `best`.
template <typename Apart>
void ascend(const Apart& apart, double size, Probe* best_in) {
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

// Maximises sd(A + t n, B) - t over the unit sphere by Newton's method on the residual, from the
// guess with the least overlap and with t just past it; then once more with t just past the
// penetration found, so that the maximum found is within that margin of the global one.
template <typename Apart>
CoreDistance penetration(const Cores& cores, const Apart& apart, const btVector3* guesses,
                         int count) {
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
  const double t = std::max(-best.lowerBound(), 0.0) + gap;
  if (t < best.t - 0.5 * gap) {
    Probe closer = probe(apart, t, best.n);
    if (closer.d.valid) {
      ascend(apart, size, &closer);
      if (closer.lowerBound() >= best.lowerBound() - 1e-15 * size) best = closer;
    }
  }
  CoreDistance out;
  out.valid = true;
  out.distance = best.lowerBound();
  out.n = best.d.n;
  out.b = best.d.b;
  out.a = best.d.a - best.n * best.t;
  return out;
}

// ---------------------------------------------------------------------------------------------
// A point or a segment against a cylinder.

struct Cylinder {
  btTransform X;  // the cylinder's frame
  int axis = 2;
  double radius = 0, half_height = 0;
};

// The signed distance of point p (cylinder frame) to the cylinder, with the nearest boundary
// point q and the outward normal there.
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
  if (rho > c.radius || std::abs(z) > c.half_height) {
    *q = radial * std::min(rho, c.radius);
    (*q)[u] = std::clamp(z, -c.half_height, c.half_height);
    const double d = (p - *q).length();
    *n = (p - *q) / d;
    return d;
  }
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

// Segment a-b (world) against the cylinder: the nearest point of the segment minimises the
// convex signed distance along it, where its slope (monotone) changes sign. Valid when the segment is
// apart, or when `overlap_ok` (then the signed distance of its deepest point).
CoreDistance segmentCylinder(const Cylinder& c, const btVector3& a_W, const btVector3& b_W,
                             bool overlap_ok) {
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

// The core of a sphere (a point) or a capsule (a segment), in world coordinates.
bool pointOrSegment(const btConvexShape& shape, const btTransform& X, btVector3* a, btVector3* b) {
  if (shape.getShapeType() == SPHERE_SHAPE_PROXYTYPE) {
    *a = *b = X.getOrigin();
    return true;
  }
  if (shape.getShapeType() == CAPSULE_SHAPE_PROXYTYPE) {
    const auto& capsule = static_cast<const btCapsuleShape&>(shape);
    btVector3 half(0, 0, 0);
    half[capsule.getUpAxis()] = capsule.getHalfHeight();
    *a = X(-half);
    *b = X(half);
    return true;
  }
  return false;
}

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

// A point or segment core (A) against a cylinder core (B); `seed()` is a direction from B to A.
template <typename Seed>
CoreDistance againstCylinder(const Cores& cores, const btVector3& a, const btVector3& b,
                             const Cylinder& c, const Seed& seed) {
  const CoreDistance direct = segmentCylinder(c, a, b, true);
  // a point is exact in closed form, and so is a segment apart from the cylinder
  if (direct.distance > 0 || (a - b).length2() == 0) return direct;
  // a penetrating segment: its deepest point's depth is only a bound
  auto apart = [&](const btVector3& shift, const btVector3&) {
    return segmentCylinder(c, a + shift, b + shift, false);
  };
  const btVector3 axis = c.X.getBasis().getColumn(c.axis);
  const btVector3 guess = seed();
  const btVector3 guesses[5] = {direct.n, guess, -guess, axis, -axis};
  const CoreDistance deep = penetration(cores, apart, guesses, 5);
  return deep.valid ? deep : direct;
}

}  // namespace

ShapeDistance signedDistance(const btConvexShape& a, const btTransform& X_W_a,
                             const btConvexShape& b, const btTransform& X_W_b) {
  // Work about the midpoint of the two frames, as Bullet does, for the rounding.
  const btVector3 offset = (X_W_a.getOrigin() + X_W_b.getOrigin()) * 0.5;
  btTransform X_a = X_W_a, X_b = X_W_b;
  X_a.getOrigin() -= offset;
  X_b.getOrigin() -= offset;
  const Cores cores(a, X_a, b, X_b);

  // Bullet's GJK + EPA normal (from b to a), run only when a penetration search needs a seed.
  auto bullet = [&] {
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver epa_solver;
    btGjkPairDetector detector(&a, &b, &simplex, &epa_solver);
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    input.m_transformA = X_a;
    input.m_transformB = X_b;
    input.m_maximumDistanceSquared = BT_LARGE_FLOAT;
    ClosestResult result;
    detector.getClosestPoints(input, result, nullptr);
    return result.has ? result.normal_on_b : cores.centreDifference();
  };

  CoreDistance core;
  btVector3 pa, pb;
  Cylinder cylinder;
  if (pointOrSegment(a, X_a, &pa, &pb) && cylinderOf(b, X_b, &cylinder)) {
    core = againstCylinder(cores, pa, pb, cylinder, bullet);
  } else if (pointOrSegment(b, X_b, &pa, &pb) && cylinderOf(a, X_a, &cylinder)) {
    const Cores swapped(b, X_b, a, X_a);  // the segment first, then swap the result back
    core = againstCylinder(swapped, pa, pb, cylinder, [&] { return -bullet(); });
    std::swap(core.a, core.b);
    core.n = -core.n;
  } else {
    Simplex last;
    core = gjk(cores, btVector3(0, 0, 0), cores.centreDifference(), &last);
    if (!core.valid || core.distance < 1e-6 * cores.size()) {
      // overlapping or nearly touching: EPA where the Minkowski difference has a volume; the
      // separated probes where it is flat, where EPA ran out of vertices, or near contact
      bool converged = false;
      CoreDistance deep;
      if (!core.valid && blowUp(cores, &last)) deep = epa(cores, last, &converged);
      if (!converged) {
        auto apart = [&](const btVector3& shift, const btVector3& n) {
          return gjk(cores, shift, n);
        };
        const btVector3 guess = bullet();
        const btVector3 guesses[5] = {deep.valid ? deep.n : btVector3(0, 0, 0), guess, -guess,
                                      core.valid ? core.n : btVector3(0, 0, 0),
                                      cores.centreDifference()};
        // (an unconverged EPA face only bounds the penetration; the probes find it)
        const CoreDistance probed = penetration(cores, apart, guesses, 5);
        if (probed.valid) deep = probed;
      }
      if (deep.valid) core = deep;
    }
  }

  ShapeDistance out;
  out.valid = core.valid;
  if (!out.valid) return out;
  out.distance = core.distance - a.getMargin() - b.getMargin();
  out.n_W_ba = core.n;
  out.p_W_b = core.b + core.n * b.getMargin() + offset;
  out.p_W_a = core.a - core.n * a.getMargin() + offset;
  return out;
}

}  // namespace glissade
