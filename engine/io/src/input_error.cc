#include "glissade/io/input_error.h"

namespace glissade {
namespace {

std::string formatInputError(const std::string& file, int line, const std::string& field,
                             const std::string& value, const std::string& expected) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": " + field + ": " + (value.empty() ? "(missing)" : value) +
         ": expected " + expected;
}

}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& field,
                       const std::string& value, const std::string& expected)
    : std::runtime_error(formatInputError(file, line, field, value, expected)) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

void InputLocation::fail(const std::string& expected) const {
  throw InputError(file, line, field, value, expected);
}

}  // namespace glissade
