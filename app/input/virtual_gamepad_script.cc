#include "input/virtual_gamepad_script.h"

#include <algorithm>
#include <limits>
#include <fstream>

#include "glissade/io/csv_row.h"
#include "glissade/io/input_error.h"

namespace glissade {
namespace {

// What a column holds.
struct Column {
  enum class Kind { kTime, kAxis, kButton, kConnected };
  Kind kind = Kind::kTime;
  int index = 0;  // PadAxis or PadButton, as an int
  std::string name;
};

std::string columnList() {
  return "t first, then any of " + padAxisNameList() + ", " + padButtonNameList() +
         ", connected, each at most once";
}

// the columns named by the header row
std::vector<Column> readHeader(const std::vector<std::string>& cells, const std::string& path,
                               int line_no) {
  std::vector<Column> columns;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string& name = cells[c];
    const std::string field = "column " + std::to_string(c + 1);
    if (c == 0) {
      if (name != "t") {
        throw InputError(path, line_no, field, name, "t (the header: " + columnList() + ")");
      }
      columns.push_back({Column::Kind::kTime, 0, name});
      continue;
    }
    Column column{Column::Kind::kConnected, 0, name};
    PadAxis axis = PadAxis::kLeftX;
    PadButton button = PadButton::kA;
    if (parsePadAxis(name, &axis)) {
      column = {Column::Kind::kAxis, static_cast<int>(axis), name};
    } else if (parsePadButton(name, &button)) {
      column = {Column::Kind::kButton, static_cast<int>(button), name};
    } else if (name != "connected") {
      throw InputError(path, line_no, field, name, "a column name: " + columnList());
    }
    for (const Column& other : columns) {
      if (other.name == name) {
        throw InputError(path, line_no, field, name, "a column not named before: " + columnList());
      }
    }
    columns.push_back(column);
  }
  return columns;
}

std::string headerText(const std::vector<Column>& columns) {
  std::string out;
  for (const Column& c : columns) out += (out.empty() ? "" : ",") + c.name;
  return out;
}

}  // namespace

VirtualGamepadScript VirtualGamepadScript::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", path, "a readable CSV file of virtual gamepad states");
  VirtualGamepadScript script;
  std::vector<Column> columns;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    // comments and blank lines
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> cells = splitCsvRow(line);
    // the header
    if (columns.empty()) {
      columns = readHeader(cells, path, line_no);
      for (const Column& c : columns) {
        if (c.kind == Column::Kind::kAxis) {
          script.axis_columns_.push_back(static_cast<PadAxis>(c.index));
        }
        if (c.kind == Column::Kind::kButton) {
          script.button_columns_.push_back(static_cast<PadButton>(c.index));
        }
        if (c.kind == Column::Kind::kConnected) script.has_connected_column_ = true;
      }
      continue;
    }
    // a row: every cell checked
    if (cells.size() != columns.size()) {
      throw InputError(path, line_no, "row", std::to_string(cells.size()) + " columns",
                       std::to_string(columns.size()) + " columns (" + headerText(columns) + ")");
    }
    GamepadState state;
    state.connected = true;
    double t = 0.0;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const Column& column = columns[c];
      const std::string& cell = cells[c];
      double v = 0.0;
      switch (column.kind) {
        case Column::Kind::kTime:
          if (!parseFiniteNumber(cell, &v) || v < 0.0) {
            throw InputError(path, line_no, column.name, cell, "a time >= 0 s");
          }
          if (!script.times_.empty() && v <= script.times_.back()) {
            throw InputError(path, line_no, column.name, cell, "a time after the previous row's");
          }
          t = v;
          break;
        case Column::Kind::kAxis: {
          const bool trigger = isTrigger(static_cast<PadAxis>(column.index));
          const double lo = trigger ? 0.0 : -1.0;
          if (!parseFiniteNumber(cell, &v) || v < lo || v > 1.0) {
            throw InputError(path, line_no, column.name, cell,
                             trigger ? "a trigger value in [0, 1]" : "a stick value in [-1, 1]");
          }
          state.axes[column.index] = v;
          break;
        }
        case Column::Kind::kButton:
          if (cell != "0" && cell != "1") {
            throw InputError(path, line_no, column.name, cell, "0 (released) or 1 (held)");
          }
          state.buttons[column.index] = cell == "1";
          break;
        case Column::Kind::kConnected:
          if (cell != "0" && cell != "1") {
            throw InputError(path, line_no, column.name, cell, "0 (unplugged) or 1 (connected)");
          }
          state.connected = cell == "1";
          break;
      }
    }
    script.times_.push_back(t);
    script.states_.push_back(state);
  }
  if (columns.empty()) {
    throw InputError(path, line_no, "header", "", "a header row: " + columnList());
  }
  if (script.times_.empty()) throw InputError(path, line_no, "rows", "", "at least one row");
  return script;
}

GamepadState VirtualGamepadScript::at(double t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  if (it == times_.begin()) {
    GamepadState rest;
    rest.connected = true;
    return rest;
  }
  return states_[static_cast<std::size_t>(it - times_.begin()) - 1];
}

double VirtualGamepadScript::nextRowAfter(double t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  return it == times_.end() ? std::numeric_limits<double>::infinity() : *it;
}

}  // namespace glissade
