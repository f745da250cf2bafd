// The recent past the panel plots: joint angles and minimum clearance (like the thesis's
// Fig. 1.7), sampled at a fixed interval of simulated time.
#pragma once

#include <vector>

#include "gui/panel_snapshot.h"

namespace glissade {

// Ring buffers of the last `capacity` samples, one every `interval` seconds of simulated time.
class PanelHistory {
 public:
  PanelHistory(int dof, int capacity = 600, double interval = 0.02);

  // Records the snapshot if `interval` has passed since the last sample.
  void add(const PanelSnapshot& snapshot);
  // Forgets every sample (after a reset).
  void clear();

  // Samples, oldest first, as floats for the plots.
  const std::vector<float>& joint(int i) const { return joints_[i]; }
  const std::vector<float>& clearance() const { return clearance_; }
  int dof() const { return static_cast<int>(joints_.size()); }

 private:
  void push(std::vector<float>* series, float value);

  int capacity_;
  double interval_;
  double last_t_ = -1e18;
  std::vector<std::vector<float>> joints_;  // [rad]
  std::vector<float> clearance_;            // [m]
};

}  // namespace glissade
