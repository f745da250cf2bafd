// A scripted game controller: the CSV that drives SDL's virtual controller in CI
// (`glissade gui --virtual-gamepad FILE.csv`).
//
//   # stick right for 1.5 s, then press a while unplugged
//   t,leftx,lefty,a,connected
//   0.0,0,0,0,1
//   0.5,0.8,0,0,1
//   2.0,0,0,1,0
//
// The header's first cell is `t`; the others are any of SDL's axis and button names
// (gamepad_state.h) and `connected`, in any order, each at most once. Rows: t [s] strictly
// increasing from 0, sticks in [-1, 1], triggers in [0, 1], buttons and connected 0 or 1; each
// row holds until the next. Lines starting with '#' and blank lines are skipped.
#pragma once

#include <string>
#include <vector>

#include "input/gamepad_state.h"

namespace glissade {

// The controller states of a CSV file, in time order.
class VirtualGamepadScript {
 public:
  // Reads FILE.csv. Any mistake is an InputError "FILE:LINE: COLUMN: VALUE: expected ...": a
  // header column that is unknown or repeated, a row of the wrong length, a bad cell, a time
  // that does not increase, no row at all.
  static VirtualGamepadScript load(const std::string& path);

  // The state at time t [s]: the last row at or before t; before the first row, connected with
  // everything at rest. Axes and buttons without a column stay at rest; without a `connected`
  // column the pad is always connected.
  GamepadState at(double t) const;
  // The time of the first row after t, or +infinity [s].
  double nextRowAfter(double t) const;
  // The time of the last row [s].
  double endTime() const { return times_.back(); }
  // The axes the file has columns for, in file order.
  const std::vector<PadAxis>& axisColumns() const { return axis_columns_; }
  // The buttons the file has columns for, in file order.
  const std::vector<PadButton>& buttonColumns() const { return button_columns_; }
  // True if the file has a `connected` column.
  bool hasConnectedColumn() const { return has_connected_column_; }

 private:
  VirtualGamepadScript() = default;

  std::vector<double> times_;         // of the rows [s]
  std::vector<GamepadState> states_;  // of the rows
  std::vector<PadAxis> axis_columns_;
  std::vector<PadButton> button_columns_;
  bool has_connected_column_ = false;
};

}  // namespace glissade
