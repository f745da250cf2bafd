#include "record/sample_writer.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "record/study_database.h"

namespace glissade::record {
namespace {

constexpr const char* kInsertSample =
    "INSERT INTO samples (trial_id, tick, t, q1, q2, q3, q4, q5, q6, q7, q8, "
    "user_vx, user_vy, user_vz, user_wx, user_wy, user_wz, "
    "exec_vx, exec_vy, exec_vz, exec_wx, exec_wy, exec_wz, "
    "ee_x, ee_y, ee_z, min_clearance, status, mode) "
    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
    "?)";

}  // namespace

SampleWriter::SampleWriter(StudyDatabase& db, std::int64_t trial_id,
                           const SampleWriterOptions& options)
    : db_(&db.db_),
      trial_id_(trial_id),
      options_(options),
      begin_(db.db_, "BEGIN IMMEDIATE"),
      commit_(db.db_, "COMMIT"),
      rollback_(db.db_, "ROLLBACK"),
      insert_(db.db_, kInsertSample) {
  if (!(options.commit_period >= 0.0)) {
    throw std::invalid_argument("SampleWriter: commit_period " +
                                std::to_string(options.commit_period) + ": expected >= 0 s");
  }
  if (options.capacity < 1 || options.decimation < 1) {
    throw std::invalid_argument("SampleWriter: capacity " + std::to_string(options.capacity) +
                                ", decimation " + std::to_string(options.decimation) +
                                ": expected both >= 1");
  }
  if (db.trialState(trial_id) != TrialState::kRunning) {
    throw std::invalid_argument("SampleWriter: trial " + std::to_string(trial_id) + " is " +
                                toString(db.trialState(trial_id)) + ", expected running");
  }
  buffer_.reserve(options.capacity);
}

SampleWriter::~SampleWriter() {
  try {
    flush();
  } catch (const RecordError&) {
    // nothing to tell from a destructor: callers that care flush() first
  }
}

void SampleWriter::add(const Sample& sample) {
  if (sample.tick % options_.decimation != 0) return;
  // refused here rather than by the NOT NULL of t at the commit, which would fail every retry
  if (sample.dof < 0 || sample.dof > kSampleMaxDof || sample.task_dim < 0 ||
      sample.task_dim > kSampleMaxTaskDim || !std::isfinite(sample.t)) {
    throw std::invalid_argument("SampleWriter::add: tick " + std::to_string(sample.tick) +
                                ": t " + std::to_string(sample.t) + ", dof " +
                                std::to_string(sample.dof) + ", task_dim " +
                                std::to_string(sample.task_dim) + ": expected a finite t, " +
                                "at most " + std::to_string(kSampleMaxDof) + " joints and " +
                                std::to_string(kSampleMaxTaskDim) + " twist components");
  }
  if (static_cast<int>(buffer_.size()) >= options_.capacity) flush();
  // the buffer keeps views of its own copies of the names, which outlive the caller's
  Sample& kept = buffer_.emplace_back(sample);
  kept.status = names_.intern(sample.status);
  kept.mode = names_.intern(sample.mode);
}

bool SampleWriter::flushIfDue(double now) {
  if (buffer_.empty()) return false;
  if (committed_once_ && now - last_commit_ < options_.commit_period) return false;
  flush();
  committed_once_ = true;
  last_commit_ = now;
  return true;
}

void SampleWriter::flush() {
  if (buffer_.empty()) return;
  begin_.run("starting a batch of samples");
  try {
    for (const Sample& s : buffer_) {
      int p = 1;
      insert_.bind(p++, trial_id_);
      insert_.bind(p++, s.tick);
      insert_.bind(p++, s.t);
      for (int i = 0; i < kSampleMaxDof; ++i, ++p) {
        if (i < s.dof) {
          insert_.bind(p, s.q[i]);
        } else {
          insert_.bindNull(p);
        }
      }
      for (const auto* twist : {&s.V_WE_user, &s.V_WE_executed}) {
        for (int i = 0; i < kSampleMaxTaskDim; ++i, ++p) {
          if (i < s.task_dim) {
            insert_.bind(p, (*twist)[i]);
          } else {
            insert_.bindNull(p);
          }
        }
      }
      for (double x : s.p_WE) insert_.bind(p++, x);
      insert_.bind(p++, s.min_clearance);
      insert_.bind(p++, s.status);
      insert_.bind(p++, s.mode);
      insert_.run("inserting a sample");
    }
    commit_.run("committing a batch of samples");
  } catch (const RecordError& error) {
    // a failed COMMIT or insert may leave the transaction open: end it, keep the batch
    if (sqlite3_get_autocommit(db_->get()) == 0) {
      sqlite3_step(rollback_.get());
      rollback_.reset();
    }
    throw RecordError(error.path(),
                      "trial " + std::to_string(trial_id_) + ": " +
                          std::to_string(buffer_.size()) + " samples not committed (" +
                          std::to_string(committed_samples_) + " before them are): " +
                          error.message(),
                      error.code());
  }
  committed_samples_ += static_cast<std::int64_t>(buffer_.size());
  ++commits_;
  buffer_.clear();
}

}  // namespace glissade::record
