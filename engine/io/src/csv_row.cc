#include "glissade/io/csv_row.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace glissade {

std::vector<std::string> splitCsvRow(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? comma : comma - start);
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    cells.push_back(cell);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

bool parseFiniteNumber(const std::string& text, double* value) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  // from_chars takes a leading minus only; a plus sign before a number is allowed here too
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+') ++first;
  double v = 0.0;
  const auto [end, error] = std::from_chars(first, last, v, std::chars_format::general);
  if (error != std::errc() || end != last || first == last || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

}  // namespace glissade
