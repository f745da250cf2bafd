#include "output/trace_writer.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "glissade/io/input_error.h"

namespace glissade {
namespace {

// Appends ",x" to `row` in the shortest form that reads back as exactly x (std::to_chars).
void appendNumber(std::string* row, double x) {
  char buffer[32];
  buffer[0] = ',';
  const std::to_chars_result r = std::to_chars(buffer + 1, buffer + sizeof buffer, x);
  row->append(buffer, r.ptr);
}

void appendInteger(std::string* row, int x) {
  char buffer[16];
  buffer[0] = ',';
  const std::to_chars_result r = std::to_chars(buffer + 1, buffer + sizeof buffer, x);
  row->append(buffer, r.ptr);
}

// Formats one tick as a row of trace.csv into `row` (cleared first).
void formatRow(const SimulationStep& s, FilterMode mode, std::string* row) {
  row->clear();
  // the time to the tenth of a millisecond (ticks are 0.1 ms or longer), the rest exactly
  char t[32];
  const std::to_chars_result r = std::to_chars(t, t + sizeof t, s.t, std::chars_format::fixed, 4);
  row->append(t, r.ptr);
  for (int i = 0; i < s.q.size(); ++i) appendNumber(row, s.q[i]);
  for (int i = 0; i < s.qd.size(); ++i) appendNumber(row, s.qd[i]);
  for (int i = 0; i < s.v_user.size(); ++i) appendNumber(row, s.v_user[i]);
  for (int i = 0; i < s.v_executed.size(); ++i) appendNumber(row, s.v_executed[i]);
  const Eigen::Vector3d p = s.X_W_E.translation();
  const Eigen::Quaterniond q(s.X_W_E.linear());
  for (const double x : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), s.min_clearance}) {
    appendNumber(row, x);
  }
  appendInteger(row, s.active_limitations);
  appendInteger(row, s.in_contact ? 1 : 0);
  *row += ',';
  *row += toString(s.status);
  *row += ',';
  *row += toString(mode);
  *row += '\n';
}

}  // namespace

TraceWriter::TraceWriter(const std::string& path, const RobotModel& robot) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw InputError(path, 0, "--out", path, "a writable directory");
  std::fprintf(file_, "t");
  for (int i = 1; i <= robot.dof(); ++i) std::fprintf(file_, ",q%d", i);
  for (int i = 1; i <= robot.dof(); ++i) std::fprintf(file_, ",qd%d", i);
  const char* twist[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 0; i < robot.task_dim(); ++i) std::fprintf(file_, ",user_%s", twist[i]);
  for (int i = 0; i < robot.task_dim(); ++i) std::fprintf(file_, ",exec_%s", twist[i]);
  std::fprintf(file_, ",ee_x,ee_y,ee_z,ee_qw,ee_qx,ee_qy,ee_qz,min_clearance,"
                      "active_limitations,in_contact,status,mode\n");
  filling_.reserve(kBlockTicks);
  pending_.reserve(kBlockTicks);
  writer_ = std::thread([this] { writeRows(); });
}

TraceWriter::~TraceWriter() { finish(); }

void TraceWriter::write(const SimulationStep& step, FilterMode mode) {
  if (file_ == nullptr) throw std::logic_error(path_ + ": a tick written to the trace after close()");
  filling_.push_back(Tick{step, mode});
  if (static_cast<int>(filling_.size()) == kBlockTicks) handOff();
}

void TraceWriter::handOff() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return pending_.empty(); });
  handed_ += static_cast<long>(filling_.size());
  pending_.swap(filling_);
  changed_.notify_all();
}

void TraceWriter::flush() {
  if (file_ == nullptr) return;
  if (!filling_.empty()) handOff();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return written_ == handed_; });
  // the writer is idle until more is handed over
  if (std::fflush(file_) != 0 && error_ == 0) error_ = errno;
}

void TraceWriter::writeRows() {
  std::vector<Tick> block;
  block.reserve(kBlockTicks);
  std::string rows;
  std::string row;
  row.reserve(1024);
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return !pending_.empty() || stopping_; });
      if (pending_.empty()) return;  // stopping, and everything handed over is written
      block.swap(pending_);
      changed_.notify_all();  // the caller may hand over its next block
    }
    rows.clear();
    for (const Tick& tick : block) {
      formatRow(tick.step, tick.mode, &row);
      rows += row;
    }
    const bool ok = std::fwrite(rows.data(), 1, rows.size(), file_) == rows.size();
    const int error = errno;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!ok && error_ == 0) error_ = error != 0 ? error : EIO;
    written_ += static_cast<long>(block.size());
    block.clear();
    changed_.notify_all();
  }
}

void TraceWriter::finish() {
  if (file_ == nullptr) return;
  flush();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  writer_.join();
  if (std::fclose(file_) != 0 && error_ == 0) error_ = errno;
  file_ = nullptr;
}

void TraceWriter::close() {
  finish();
  if (error_ != 0) {
    const int error = error_;
    error_ = 0;
    throw std::runtime_error(path_ + ": the trace could not be written: " + std::strerror(error));
  }
}

}  // namespace glissade
