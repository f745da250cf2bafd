// Mesh files made the way the world makes them, for the tests of the mesh readers and the scan
// pipeline: generated shapes written as STL triangle soups (every triangle with its own corners,
// as float32), COLLADA documents with a unit and an up axis.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include "glissade/io/triangle_soup.h"

namespace glissade::testing {

// A torus about the z axis, `n` segments around it and `m` around its tube, outward
// counter-clockwise: n x m vertices, 2 n m triangles [m].
inline TriangleSoup torusMesh(double major_radius, double minor_radius, int n, int m) {
  TriangleSoup torus;
  for (int i = 0; i < n; ++i) {
    const double u = 2.0 * M_PI * i / n;
    for (int j = 0; j < m; ++j) {
      const double v = 2.0 * M_PI * j / m;
      const double rho = major_radius + minor_radius * std::cos(v);
      torus.vertices.emplace_back(rho * std::cos(u), rho * std::sin(u), minor_radius * std::sin(v));
    }
  }
  auto at = [&](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      torus.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      torus.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return torus;
}

// The bytes of `mesh` as a binary STL, as CAD exporters write it: per triangle its facet normal
// from the corners' winding, the three corners (float32 little-endian) and a zero attribute;
// `header` as the 80-byte header's start.
inline std::string binaryStlBytes(const TriangleSoup& mesh, const std::string& header = "glissade test") {
  std::string bytes(80, '\0');
  bytes.replace(0, std::min<std::size_t>(header.size(), 80), header.substr(0, 80));
  auto put32 = [&bytes](std::uint32_t value) {
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>(value >> (8 * k) & 0xff));
  };
  auto putFloat = [&put32](double value) {
    const float f = static_cast<float>(value);
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put32(bits);
  };
  put32(static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d normal = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).normalized();
    for (int k = 0; k < 3; ++k) putFloat(normal[k]);
    for (int corner : t) {
      for (int k = 0; k < 3; ++k) putFloat(mesh.vertices[corner][k]);
    }
    bytes.append(2, '\0');
  }
  return bytes;
}

// The text of `mesh` as an ASCII STL, corners with 9 significant digits.
inline std::string asciiStlText(const TriangleSoup& mesh, const std::string& name = "part") {
  std::string text = "solid " + name + "\n";
  char line[160];
  for (const auto& t : mesh.triangles) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (int corner : t) {
      const Eigen::Vector3d& v = mesh.vertices[corner];
      std::snprintf(line, sizeof line, "      vertex %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
      text += line;
    }
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid " + name + "\n";
}

// The number of edges of `mesh` not shared by exactly two triangles (0 for a closed, manifold,
// connected-through-vertices surface).
inline int openEdges(const TriangleSoup& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  int open = 0;
  for (const auto& [edge, count] : uses) open += count != 2;
  return open;
}

// A COLLADA document of one triangle mesh with `unit_metres` per unit and `up_axis` (X_UP,
// Y_UP, Z_UP or "" for none), the mesh under a node translated by `node_offset` (file units).
inline std::string colladaText(const TriangleSoup& mesh, const std::string& unit_metres,
                               const std::string& up_axis, const Eigen::Vector3d& node_offset) {
  std::string text =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
      "  <asset>\n    <contributor><authoring_tool>glissade test</authoring_tool></contributor>\n";
  if (!unit_metres.empty()) text += "    <unit name=\"unit\" meter=\"" + unit_metres + "\"/>\n";
  if (!up_axis.empty()) text += "    <up_axis>" + up_axis + "</up_axis>\n";
  text += "  </asset>\n  <library_geometries>\n    <geometry id=\"shape\" name=\"shape\">\n      <mesh>\n"
          "        <source id=\"shape-positions\">\n          <float_array id=\"shape-positions-array\" count=\"" +
          std::to_string(3 * mesh.vertices.size()) + "\">";
  char number[112];
  for (const Eigen::Vector3d& v : mesh.vertices) {
    std::snprintf(number, sizeof number, "%.9g %.9g %.9g ", v.x(), v.y(), v.z());
    text += number;
  }
  text += "</float_array>\n          <technique_common>\n            <accessor source=\"#shape-positions-array\" count=\"" +
          std::to_string(mesh.vertices.size()) +
          "\" stride=\"3\">\n              <param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
          "<param name=\"Z\" type=\"float\"/>\n            </accessor>\n          </technique_common>\n        </source>\n"
          "        <vertices id=\"shape-vertices\"><input semantic=\"POSITION\" source=\"#shape-positions\"/></vertices>\n"
          "        <triangles count=\"" + std::to_string(mesh.triangles.size()) +
          "\">\n          <input semantic=\"VERTEX\" source=\"#shape-vertices\" offset=\"0\"/>\n          <p>";
  for (const auto& t : mesh.triangles) {
    text += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " ";
  }
  std::snprintf(number, sizeof number, "%.9g %.9g %.9g", node_offset.x(), node_offset.y(), node_offset.z());
  text += "</p>\n        </triangles>\n      </mesh>\n    </geometry>\n  </library_geometries>\n"
          "  <library_visual_scenes>\n    <visual_scene id=\"scene\" name=\"scene\">\n"
          "      <node id=\"part\" name=\"part\">\n        <translate>" + std::string(number) +
          "</translate>\n        <instance_geometry url=\"#shape\"/>\n      </node>\n    </visual_scene>\n"
          "  </library_visual_scenes>\n  <scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
  return text;
}

}  // namespace glissade::testing
