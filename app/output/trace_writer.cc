#include "output/trace_writer.h"

#include <charconv>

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
  row_.reserve(1024);
}

TraceWriter::~TraceWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TraceWriter::write(const SimulationStep& s, FilterMode mode) {
  row_.clear();
  // the time to the tenth of a millisecond (ticks are 0.1 ms or longer), the rest exactly
  char t[32];
  const std::to_chars_result r = std::to_chars(t, t + sizeof t, s.t, std::chars_format::fixed, 4);
  row_.append(t, r.ptr);
  for (int i = 0; i < s.q.size(); ++i) appendNumber(&row_, s.q[i]);
  for (int i = 0; i < s.qd.size(); ++i) appendNumber(&row_, s.qd[i]);
  for (int i = 0; i < s.v_user.size(); ++i) appendNumber(&row_, s.v_user[i]);
  for (int i = 0; i < s.v_executed.size(); ++i) appendNumber(&row_, s.v_executed[i]);
  const Eigen::Vector3d p = s.X_W_E.translation();
  const Eigen::Quaterniond q(s.X_W_E.linear());
  for (const double x : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), s.min_clearance}) {
    appendNumber(&row_, x);
  }
  appendInteger(&row_, s.active_limitations);
  appendInteger(&row_, s.in_contact ? 1 : 0);
  row_ += ',';
  row_ += toString(s.status);
  row_ += ',';
  row_ += toString(mode);
  row_ += '\n';
  std::fwrite(row_.data(), 1, row_.size(), file_);
}

void TraceWriter::flush() {
  if (file_ != nullptr) std::fflush(file_);
}

}  // namespace glissade
