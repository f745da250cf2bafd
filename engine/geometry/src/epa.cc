#include "epa.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace glissade {
namespace {

// A triangle of the polytope grown inside the Minkowski difference.
struct EpaFace {
  int v[3];  // its vertices, counter-clockwise seen from outside
  btVector3 n;  // outward unit normal
  double d;     // distance of its plane from the origin
  bool alive;
};

// The polytope: its vertices, its faces (dead ones kept until a sweep) and a horizon.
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

constexpr int kMaxVertices = 2048;  // the vertex budget

// The face ijk with its outward normal and plane; false if it is degenerate.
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

}  // namespace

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

CoreDistance epa(const Cores& cores, const Simplex& tetra, bool* converged) {
  *converged = false;
  EpaBuffers& buf = epaBuffers();
  std::vector<Vertex>& v = buf.vertices;
  std::vector<EpaFace>& faces = buf.faces;
  // the tetrahedron's faces, with outward normals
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
  // grow the polytope at its face nearest the origin until the support there adds nothing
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

}  // namespace glissade
