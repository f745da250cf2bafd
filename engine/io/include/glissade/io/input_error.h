// The error raised when a file or an argument is not what glissade expects.
#pragma once

#include <stdexcept>
#include <string>

namespace glissade {

// Bad input, rejected at the boundary. what() reads
//   "FILE:LINE: FIELD: VALUE: expected WHAT"
// so that a user can go straight to the mistake. Callers at the edge exit with code 2.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& field,
             const std::string& value, const std::string& expected);

  // Builds an error from an already formatted message (e.g. a command-line argument).
  explicit InputError(const std::string& message);
};

// Where a value was read, kept to report an error found later (a scan decomposed after its scene
// was read names the scene's line).
struct InputLocation {
  std::string file;
  int line = 0;
  std::string field;
  std::string value;

  // The InputError of this value with what was expected.
  [[noreturn]] void fail(const std::string& expected) const;
};

}  // namespace glissade
