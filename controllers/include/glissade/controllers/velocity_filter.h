// All filters behind one mode switch, with the command checked at the edge.
#pragma once

#include "glissade/controllers/qp_filter.h"
#include "glissade/controllers/sliding_filter.h"
#include "glissade/controllers/stop_filter.h"
#include "glissade/controllers/vsd_filter.h"

namespace glissade {

// The filter modes a user can choose.
enum class FilterMode { kOff, kStop, kVsd, kTrTr, kTtRr, kQp };

// Returns "off", "stop", "vsd", "tr-tr", "tt-rr" or "qp".
const char* toString(FilterMode mode);
// Parses a mode name; returns false if `name` is not one.
bool parseFilterMode(const char* name, FilterMode* mode);

// Settings fixed at construction.
struct VelocityFilterConfig {
  int task_dim = 6;                // 3 (translation) or 6 (twist)
  double period = 0.002;           // control period [s]
  double max_linear_speed = 2.0;   // commands above this are out of range [m/s]
  double max_angular_speed = 6.0;  // commands above this are out of range [rad/s]
  SlidingParameters sliding;
  VsdParameters vsd;
};

// The control-tick entry point for the filtering step: validates the command (NaN, infinite or
// out of range gives zero and kInvalidCommand, counted), then runs the selected filter.
// update() never allocates and never throws.
class VelocityFilter {
 public:
  explicit VelocityFilter(const VelocityFilterConfig& config);

  FilterStatus update(const FilterInput& input, FilterOutput* output);

  void setMode(FilterMode mode);
  FilterMode mode() const { return mode_; }
  // Restarts stateful filters (VSD).
  void reset();
  // Commands rejected at the edge since construction.
  long invalidCommands() const { return invalid_commands_; }
  const VelocityFilterConfig& config() const { return config_; }
  VsdFilter& vsd() { return vsd_; }

 private:
  bool commandIsValid(const VectorT& v) const;

  VelocityFilterConfig config_;
  FilterMode mode_ = FilterMode::kTrTr;
  SlidingFilter tr_tr_;
  SlidingFilter tt_rr_;
  StopFilter stop_;
  VsdFilter vsd_;
  QpFilter qp_;
  long invalid_commands_ = 0;
};

}  // namespace glissade
