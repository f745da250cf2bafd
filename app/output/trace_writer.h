// trace.csv: one row per control tick of a simulation.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "glissade/sim/simulation.h"

namespace glissade {

// Writes the columns t, q*, qd*, user twist, executed twist, end-effector position and
// quaternion, min_clearance, active_limitations, in_contact, status, mode. Numbers are written
// in the shortest form that reads back exactly (std::to_chars), t to 0.1 ms.
//
// The rows are formatted and written by a thread of the writer's own: write() only copies the
// tick into a block of kBlockTicks, and a full block is handed over whole. The caller waits only
// when the writer is a whole block behind, so memory stays bounded (three blocks) and no row is
// dropped.
class TraceWriter {
 public:
  // Ticks per block handed to the writing thread.
  static constexpr int kBlockTicks = 256;

  // Opens `path` and writes the header; throws InputError if it cannot be created.
  TraceWriter(const std::string& path, const RobotModel& robot);
  // Writes what is left and closes the file; an error is not reported (call close() for that).
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Queues one tick, run in filter mode `mode` (a std::logic_error after close()).
  void write(const SimulationStep& step, FilterMode mode);
  // Returns once every tick queued so far is written to the file.
  void flush();
  // Writes what is left and closes the file; throws std::runtime_error naming the file if any
  // row could not be written (a full disk). Later calls do nothing.
  void close();

 private:
  struct Tick {
    SimulationStep step;
    FilterMode mode = FilterMode::kTrTr;
  };

  void handOff();    // gives the filling block to the writer, waiting while it is a block behind
  void writeRows();  // the writing thread
  void finish();     // flushes, stops the thread and closes the file (the error stays in error_)

  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<Tick> filling_;  // the caller's block

  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Tick> pending_;  // handed over, not yet taken by the writer
  long handed_ = 0;            // ticks handed over
  long written_ = 0;           // ticks written by the writer
  bool stopping_ = false;
  int error_ = 0;              // errno of the first failed write, 0 if none
  std::thread writer_;
};

}  // namespace glissade
