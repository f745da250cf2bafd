// trace.csv: one row per control tick of a simulation.
#pragma once

#include <cstdio>
#include <string>

#include "glissade/sim/simulation.h"

namespace glissade {

// Writes the columns t, q*, qd*, user twist, executed twist, end-effector position and
// quaternion, min_clearance, active_limitations, in_contact, status, mode. Numbers are written
// in the shortest form that reads back exactly (std::to_chars), t to 0.1 ms.
class TraceWriter {
 public:
  // Opens `path` and writes the header; throws InputError if it cannot be created.
  TraceWriter(const std::string& path, const RobotModel& robot);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Writes one tick, run in filter mode `mode`.
  void write(const SimulationStep& step, FilterMode mode);
  // Writes what is buffered to the file.
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::string row_;  // one row, formatted before it is written (its capacity kept)
};

}  // namespace glissade
