// The rows of glissade's small CSV inputs (command scripts, virtual-gamepad scripts): cells
// split on commas and trimmed, numbers read the same way whatever the locale.
#pragma once

#include <string>
#include <vector>

namespace glissade {

// The cells of one row, each trimmed of spaces, tabs and a carriage return. Every comma ends a
// cell: "a,b," has three cells, the last empty, so that a stray comma shows as a column too many.
std::vector<std::string> splitCsvRow(const std::string& line);

// Reads `text` whole as a finite decimal number ("1", "-0.25", "+3e-2"): false for anything else
// (an empty cell, trailing characters, "nan", "inf", a value out of double's range). Independent
// of the C locale, so "0.5" reads the same under a locale whose decimal mark is a comma.
bool parseFiniteNumber(const std::string& text, double* value);

}  // namespace glissade
