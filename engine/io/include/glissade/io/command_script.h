// A recorded or scripted user command: CSV rows `t,vx,vy,vz,wx,wy,wz`, each held until the next.
#pragma once

#include <string>
#include <vector>

#include "glissade/kinematics/notation.h"

namespace glissade {

// The commands of a CSV file, in time order.
class CommandScript {
 public:
  // Reads FILE.csv. Rows are `t,vx,vy,vz[,wx,wy,wz]` (SI units); a first row of names is a
  // header; times must increase; a 3-D robot takes 4 columns, a 6-D robot 7 (or 4, rotation 0).
  // Errors name the file, line, column and value (InputError).
  // Rows faster than `max_linear` [m/s] or `max_angular` [rad/s] are rejected too.
  static CommandScript load(const std::string& path, int task_dim, double max_linear = 2.0,
                            double max_angular = 6.0);

  // The command in force at time t (zero before the first row).
  VectorT at(double t) const;
  // Time of the last row [s].
  double endTime() const { return times_.empty() ? 0.0 : times_.back(); }

 private:
  int task_dim_ = 6;
  std::vector<double> times_;
  std::vector<VectorT> commands_;
};

}  // namespace glissade
