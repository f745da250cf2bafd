// Runs the built glissade binary for CLI tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>
#include <utility>

namespace glissade::testing {

// Runs `glissade ARGS`; returns its exit code and what it printed on standard error.
inline std::pair<int, std::string> runGlissade(const std::string& args) {
  const std::string cmd = std::string(GLISSADE_BINARY) + " " + args + " 2>&1 >/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string err;
  std::array<char, 256> buf;
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) err += buf.data();
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), err};
}

}  // namespace glissade::testing
