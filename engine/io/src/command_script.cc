#include "glissade/io/command_script.h"

#include <algorithm>
#include <fstream>

#include "glissade/io/csv_row.h"
#include "glissade/io/input_error.h"

namespace glissade {

CommandScript CommandScript::load(const std::string& path, int task_dim, double max_linear,
                                  double max_angular) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", path, "a readable CSV file of t,vx,vy,vz,wx,wy,wz");
  static const char* names[7] = {"t", "vx", "vy", "vz", "wx", "wy", "wz"};
  CommandScript script;
  script.task_dim_ = task_dim;
  std::string line;
  int line_no = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCsvRow(line);
    if (first && cells[0] == "t") {
      first = false;  // a header row
      continue;
    }
    first = false;
    const int want = task_dim == 6 ? 7 : 4;
    if (static_cast<int>(cells.size()) != want && !(task_dim == 6 && cells.size() == 4)) {
      throw InputError(path, line_no, "row", std::to_string(cells.size()) + " columns",
                       std::to_string(want) + " columns (t,vx,vy,vz" +
                           std::string(task_dim == 6 ? ",wx,wy,wz)" : ")"));
    }
    double values[7] = {0, 0, 0, 0, 0, 0, 0};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (!parseFiniteNumber(cells[c], &values[c])) {
        throw InputError(path, line_no, names[c], cells[c], "a finite number");
      }
    }
    if (!script.times_.empty() && values[0] <= script.times_.back()) {
      throw InputError(path, line_no, "t", cells[0], "a time after the previous row's");
    }
    if (values[0] < 0) throw InputError(path, line_no, "t", cells[0], "a time >= 0 s");
    VectorT v(task_dim);
    for (int i = 0; i < task_dim; ++i) v[i] = values[i + 1];
    if (v.head<3>().norm() > max_linear) {
      throw InputError(path, line_no, "vx,vy,vz", std::to_string(v.head<3>().norm()) + " m/s",
                       "a speed of at most " + std::to_string(max_linear) + " m/s");
    }
    if (task_dim == 6 && v.tail<3>().norm() > max_angular) {
      throw InputError(path, line_no, "wx,wy,wz", std::to_string(v.tail<3>().norm()) + " rad/s",
                       "an angular speed of at most " + std::to_string(max_angular) + " rad/s");
    }
    script.times_.push_back(values[0]);
    script.commands_.push_back(v);
  }
  if (script.times_.empty()) throw InputError(path, line_no, "rows", "", "at least one command row");
  return script;
}

VectorT CommandScript::at(double t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  if (it == times_.begin()) return VectorT::Zero(task_dim_);
  return commands_[static_cast<std::size_t>(it - times_.begin()) - 1];
}

}  // namespace glissade
