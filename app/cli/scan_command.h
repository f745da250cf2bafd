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
  std::string units;                   // "mm", "cm" or "m": the scale by name ("" for --scale)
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
  double max_margin = 0.02;            // parts are split until every margin is within this [m]
  int part_budget = 256;               // most parts the splitting may reach
  double max_size = 20.0;              // a larger scan (bounding-box diagonal) is refused [m]
  bool progress = true;                // progress on standard error: a bar on a terminal, else
                                       // one line per stage (its name and time)
};

// Reads, cleans and decomposes the scan, writes the scene or fragment and returns the report.
// What is written is loaded back (a fragment through a scene that includes it) from a file
// beside the output before it takes the output's name, so that a scene glissade cannot load is
// never left behind. Bad input is an InputError, with nothing written.
nlohmann::json scanToScene(const ScanOptions& options);

// The report as text for the terminal.
std::string scanReportText(const nlohmann::json& report);

}  // namespace glissade
