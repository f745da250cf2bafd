#include "output/trace_writer.h"

#include "glissade/io/input_error.h"

namespace glissade {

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
}

TraceWriter::~TraceWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TraceWriter::write(const SimulationStep& s, FilterMode mode) {
  std::fprintf(file_, "%.4f", s.t);
  for (int i = 0; i < s.q.size(); ++i) std::fprintf(file_, ",%.9g", s.q[i]);
  for (int i = 0; i < s.qd.size(); ++i) std::fprintf(file_, ",%.9g", s.qd[i]);
  for (int i = 0; i < s.v_user.size(); ++i) std::fprintf(file_, ",%.9g", s.v_user[i]);
  for (int i = 0; i < s.v_executed.size(); ++i) std::fprintf(file_, ",%.9g", s.v_executed[i]);
  const Eigen::Vector3d p = s.X_W_E.translation();
  const Eigen::Quaterniond q(s.X_W_E.linear());
  std::fprintf(file_, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d,%s,%s\n", p.x(), p.y(), p.z(),
               q.w(), q.x(), q.y(), q.z(), s.min_clearance, s.active_limitations,
               s.in_contact ? 1 : 0, toString(s.status), toString(mode));
}

void TraceWriter::flush() {
  if (file_ != nullptr) std::fflush(file_);
}

}  // namespace glissade
