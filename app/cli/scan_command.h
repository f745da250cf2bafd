// `glissade scan`: a scanned mesh or point cloud to conservative convex obstacles in a scene or
// a scene fragment, with no hand work (the engine's scan pipeline; thesis chapter 2).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace glissade {

// Arguments of `glissade scan`.
struct ScanOptions {
  std::string input;                   // a mesh (PLY, OBJ, STL, OFF) or a cloud (XYZ, PWN, PLY)
  std::string out;                     // the scene (or fragment) file to write
  bool fragment = false;               // write a fragment other scenes include, not a scene
  std::string base_scene = "ch3-zones";  // robot, start, task and other obstacles come from it
  bool replace_obstacles = false;      // drop the base scene's obstacles
  double scale = 1.0;                  // input units to metres [m per unit]
  std::string up = "z";                // the input's up axis: z or y
  std::vector<double> rpy;             // then turned (fixed-axis x, y, z) [rad]
  std::vector<double> translate;       // then moved into the robot's base frame [m]
  std::vector<double> crop;            // keep triangles inside xmin,ymin,zmin,xmax,ymax,zmax [m]
  double min_piece = 0.01;             // drop disconnected pieces with fewer triangles than this
                                       // fraction of the mesh (noise) [-]
  int outlier_neighbours = 16;         // statistical outlier removal: neighbours (0: off)
  double outlier_sigmas = 3.0;         // and standard deviations
  int parts = 32;                      // most convex parts
  int max_vertices = 64;               // most vertices per part
  double concavity = 0.01;             // of the bounding diagonal [-]
  int decimate = 2000;                 // triangles the mesh is decimated to first
  bool progress = true;                // a progress bar on standard error
};

// Reads, cleans and decomposes the scan, writes the scene or fragment (checked by loading it
// back, a fragment through a scene that includes it) and returns the report. Bad input is an
// InputError.
nlohmann::json scanToScene(const ScanOptions& options);

// The report as text for the terminal.
std::string scanReportText(const nlohmann::json& report);

}  // namespace glissade
