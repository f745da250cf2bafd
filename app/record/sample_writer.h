// Samples of a trial, buffered in memory and committed to the study database in batches.
//
// One transaction per batch instead of one per sample: SQLite's cost is per commit, not per row.
// Called every tick, flushIfDue(now) commits at least every commit_period (100 ms by default),
// so a crash (kill -9) loses at most the samples of the last commit_period. Inserting reuses
// prepared statements and a buffer reserved up front: nothing is allocated per sample.
// A batch of 100 six-joint samples takes about 0.25 ms to insert and commit, but the commit
// that crosses SQLite's automatic checkpoint (about every 4 MB of log) also syncs the file and
// may take tens of milliseconds: call flushIfDue from the thread that records, not from inside
// a hard real-time control tick. A sample takes about 150 bytes of file (540 MB per hour at
// 1 kHz): decimation keeps fewer.
#pragma once

#include <cstdint>
#include <vector>

#include "record/sample.h"
#include "record/sqlite_handles.h"

namespace glissade::record {

class StudyDatabase;

// Settings of a SampleWriter.
struct SampleWriterOptions {
  double commit_period = 0.1;  // longest a sample waits in the buffer for flushIfDue [s]
  int capacity = 1024;         // samples buffered at most: a full buffer commits at once
  int decimation = 1;          // keep the ticks that are multiples of this (1: every tick)
};

// Writes the samples of one trial. Uses its database's connection: it must not outlive it, and
// both are used from one thread.
class SampleWriter {
 public:
  // Writes samples of `trial_id`, which must be a running trial of `db`.
  SampleWriter(StudyDatabase& db, std::int64_t trial_id, const SampleWriterOptions& options = {});
  // Commits what is still buffered, but cannot report a failure: call flush() first.
  ~SampleWriter();
  SampleWriter(const SampleWriter&) = delete;
  SampleWriter& operator=(const SampleWriter&) = delete;

  // Buffers `sample` (unless decimated out), committing the buffer first if it is full; throws
  // RecordError if that commit fails, and then the sample is not taken. Throws
  // std::invalid_argument for a t that is not finite or a dof or task_dim out of range; NaN
  // anywhere else is stored as NULL.
  void add(const Sample& sample);
  // Commits the buffer if it holds samples and either nothing was committed yet or `now` is at
  // least commit_period past the last commit through flushIfDue; returns whether it committed.
  // `now` is a monotonic clock [s] (the caller's, so that tests can drive it).
  bool flushIfDue(double now);
  // Commits the buffer now. On failure (RecordError: SQLITE_FULL, SQLITE_IOERR, ...) the batch
  // is rolled back and stays buffered for another try; earlier batches are untouched.
  void flush();

  int pending() const { return static_cast<int>(buffer_.size()); }
  std::int64_t committedSamples() const { return committed_samples_; }
  std::int64_t commits() const { return commits_; }

 private:
  SqliteConnection* db_ = nullptr;
  std::int64_t trial_id_ = 0;
  SampleWriterOptions options_;
  NameTable names_;              // status and mode of the buffered samples
  std::vector<Sample> buffer_;   // capacity reserved once
  SqliteStatement begin_;
  SqliteStatement commit_;
  SqliteStatement rollback_;
  SqliteStatement insert_;
  bool committed_once_ = false;
  double last_commit_ = 0.0;     // `now` of the last commit by flushIfDue [s]
  std::int64_t committed_samples_ = 0;
  std::int64_t commits_ = 0;
};

}  // namespace glissade::record
