// The limits a scene's hull obstacles and scan recipes are held to: one set, used by the scene
// reader (which refuses what lies outside them) and by the scan pipeline and `glissade scan`
// (which check what they made against them before anything is written), so that a scan never
// writes a scene that glissade then refuses to load.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace glissade {

// A hull obstacle's margin [m]: at most this.
inline constexpr double kMostHullMargin = 0.1;

// A hull obstacle's points: at least this many, spanning a volume (below).
inline constexpr int kLeastHullPoints = 4;

// Points span a volume when the smallest eigenvalue of their scatter is above this fraction of
// the largest [-].
inline constexpr double kLeastHullSpread = 1e-12;

// A scan recipe's numbers (`glissade scan`'s options and a scene's `scans:` entries).
inline constexpr double kLeastScanScale = 1e-6;    // input units to metres [m per unit]
inline constexpr double kMostScanScale = 1e6;
inline constexpr int kMostScanParts = 10000;       // parts from HACD, and the split budget
inline constexpr int kLeastHullVertices = 4;       // vertices per part
inline constexpr int kMostHullVertices = 4096;
inline constexpr int kLeastDecimation = 100;       // triangles decimated to
inline constexpr int kMostDecimation = 10000000;
inline constexpr double kDefaultScanMargin = 0.02;  // --max-margin's default [m]
inline constexpr int kDefaultPartBudget = 256;      // --part-budget's default
inline constexpr double kDefaultScanSize = 20.0;    // --max-size's default: across [m]
inline constexpr double kMostScanSize = 1000.0;     // --max-size's largest [m]

// True when `points` are at least kLeastHullPoints spanning a volume: the smallest eigenvalue
// of their scatter about their mean above kLeastHullSpread of the largest.
bool hullSpansVolume(const std::vector<Eigen::Vector3d>& points);

}  // namespace glissade
