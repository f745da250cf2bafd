// Scans made the way scanners and people make them, generated in the tests with seeded draws:
// a room's LiDAR cloud in metres, a flat table top seen from one side, meshes in other units.
// Shared by the scan tests (tests/engine/scan/, tests/app/cli/).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "glissade/io/triangle_soup.h"

namespace glissade::testing {

// A rectangle's points: `count` uniform draws on origin + u a + v b, u, v in [0, 1], each moved
// by normal noise of `noise` [m] along a x b.
inline void addRectanglePoints(const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, int count, double noise,
                               std::mt19937_64* rng, std::vector<Eigen::Vector3d>* points) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Eigen::Vector3d n = a.cross(b).normalized();
  for (int i = 0; i < count; ++i) {
    points->push_back(origin + unit(*rng) * a + unit(*rng) * b + noise * gauss(*rng) * n);
  }
}

// A room's rectangles [m]: a 6 x 5 m floor, four walls 2.5 m high, a table (a 1.2 x 0.8 m top
// at 0.75 m, four legs) and a cabinet (0.5 x 0.4 x 1.8 m). Each is origin + u a + v b, u, v in
// [0, 1]; a x b points into the room's air for the floor and the walls.
struct RoomFace {
  Eigen::Vector3d origin, a, b;
};
inline std::vector<RoomFace> roomFaces() {
  std::vector<RoomFace> faces = {
      {{0, 0, 0}, {6, 0, 0}, {0, 5, 0}},        // floor
      {{0, 0, 0}, {0, 5, 0}, {0, 0, 2.5}},      // walls
      {{6, 0, 0}, {0, 0, 2.5}, {0, 5, 0}},
      {{0, 0, 0}, {0, 0, 2.5}, {6, 0, 0}},
      {{0, 5, 0}, {6, 0, 0}, {0, 0, 2.5}},
      {{2, 1.5, 0.75}, {1.2, 0, 0}, {0, 0.8, 0}},  // table top, seen from above
  };
  for (const Eigen::Vector3d& leg : {Eigen::Vector3d(2.05, 1.55, 0), Eigen::Vector3d(3.1, 1.55, 0),
                                     Eigen::Vector3d(2.05, 2.2, 0), Eigen::Vector3d(3.1, 2.2, 0)}) {
    faces.push_back({leg, {0.05, 0, 0}, {0, 0, 0.75}});
    faces.push_back({leg + Eigen::Vector3d(0, 0.05, 0), {0, 0, 0.75}, {0.05, 0, 0}});
  }
  const Eigen::Vector3d cabinet(4.8, 4.2, 0);  // its sides and top
  faces.push_back({cabinet, {0.5, 0, 0}, {0, 0, 1.8}});
  faces.push_back({cabinet, {0, 0, 1.8}, {0, 0.4, 0}});
  faces.push_back({cabinet + Eigen::Vector3d(0.5, 0, 0), {0, 0.4, 0}, {0, 0, 1.8}});
  faces.push_back({cabinet + Eigen::Vector3d(0, 0, 1.8), {0.5, 0, 0}, {0, 0.4, 0}});
  return faces;
}

// The room as a LiDAR scan of it sees it [m]: about `count` points on roomFaces() in proportion
// to their areas, `noise` of normal noise (3 mm) and 0.2 % stray points in the room's air.
// Without noise and strays it is a cloud sampled from the room's CAD model, every point exactly
// on its plane.
inline std::vector<Eigen::Vector3d> roomCloud(int count, std::uint64_t seed, double noise = 0.003,
                                              bool strays = true) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector3d> points;
  const std::vector<RoomFace> faces = roomFaces();
  double area = 0.0;
  for (const RoomFace& f : faces) area += f.a.cross(f.b).norm();
  for (const RoomFace& f : faces) {
    const int n = static_cast<int>(std::lround(0.998 * count * f.a.cross(f.b).norm() / area));
    addRectanglePoints(f.origin, f.a, f.b, n, noise, &rng, &points);
  }
  if (!strays) return points;
  // stray returns in the air (dust, a passer-by)
  std::uniform_real_distribution<double> x(0.5, 5.5), y(0.5, 4.5), z(0.2, 2.3);
  for (int i = 0; i < count / 500; ++i) points.emplace_back(x(rng), y(rng), z(rng));
  return points;
}

// The room as its CAD model exports it: two triangles per rectangle, each with its own corners
// (a soup, as STL holds it). With `outward`, every triangle is wound the other way, so the
// floor's and the walls' normals point out of the room (the room drawn as a solid box).
inline TriangleSoup roomMesh(bool outward) {
  TriangleSoup mesh;
  for (const RoomFace& f : roomFaces()) {
    const Eigen::Vector3d p = f.origin, q = f.origin + f.a, r = f.origin + f.a + f.b, s = f.origin + f.b;
    for (const std::array<Eigen::Vector3d, 3>& t : {std::array<Eigen::Vector3d, 3>{p, q, r},
                                                    std::array<Eigen::Vector3d, 3>{p, r, s}}) {
      const int v = static_cast<int>(mesh.vertices.size());
      mesh.vertices.insert(mesh.vertices.end(), t.begin(), t.end());
      mesh.triangles.push_back(outward ? std::array<int, 3>{v, v + 2, v + 1} : std::array<int, 3>{v, v + 1, v + 2});
    }
  }
  return mesh;
}

// Points of the room's air at least 0.3 m from its floor, walls, table and cabinet, seeded.
inline std::vector<Eigen::Vector3d> roomAirPoints(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(0.3, 5.7), y(0.3, 4.7), z(0.3, 2.2);
  std::vector<Eigen::Vector3d> points;
  while (static_cast<int>(points.size()) < count) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const bool near_table = p.x() > 1.7 && p.x() < 3.5 && p.y() > 1.2 && p.y() < 2.6 && p.z() < 1.05;
    const bool near_cabinet = p.x() > 4.5 && p.y() > 3.9 && p.z() < 2.1;
    if (!near_table && !near_cabinet) points.push_back(p);
  }
  return points;
}

// A table top seen from one side by a depth camera [m]: 1.2 x 0.8 m at height 0.75 m, `noise` of
// normal noise on its height.
inline std::vector<Eigen::Vector3d> tableTopCloud(int count, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector3d> points;
  addRectanglePoints({0.3, -0.4, 0.75}, {1.2, 0, 0}, {0, 0.8, 0}, count, noise, &rng, &points);
  return points;
}

// `points` as an XYZ file, one "x y z" line each, 9 significant digits.
inline std::string xyzText(const std::vector<Eigen::Vector3d>& points) {
  std::string text;
  text.reserve(points.size() * 32);
  char line[96];
  for (const Eigen::Vector3d& p : points) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    text += line;
  }
  return text;
}

}  // namespace glissade::testing
