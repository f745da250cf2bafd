// Runs the built glissade binary for CLI tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>
#include <utility>

namespace glissade::testing {

// Runs a shell command; returns its exit code and what it printed on standard output.
inline std::pair<int, std::string> runShell(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 256> buf;
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

// Runs `glissade ARGS`; returns its exit code and what it printed on standard error.
inline std::pair<int, std::string> runGlissade(const std::string& args) {
  return runShell(std::string(GLISSADE_BINARY) + " " + args + " 2>&1 >/dev/null");
}

// Runs `glissade ARGS`; returns its exit code and what it printed on standard output (standard
// error goes to the test's log).
inline std::pair<int, std::string> runGlissadeOut(const std::string& args) {
  return runShell(std::string(GLISSADE_BINARY) + " " + args);
}

}  // namespace glissade::testing
