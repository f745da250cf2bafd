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

// "GLISSADE_BINARY ARGS", built by appending (GCC 12 warns falsely, -Warray-bounds, about the
// inlined copy in `std::string(literal) + " " + args`)
inline std::string glissadeCommand(const std::string& args) {
  std::string command = GLISSADE_BINARY;
  command.append(1, ' ').append(args);
  return command;
}

// Runs `glissade ARGS`; returns its exit code and what it printed on standard error.
inline std::pair<int, std::string> runGlissade(const std::string& args) {
  return runShell(glissadeCommand(args) + " 2>&1 >/dev/null");
}

// Runs `glissade ARGS`; returns its exit code and what it printed on standard output (standard
// error goes to the test's log).
inline std::pair<int, std::string> runGlissadeOut(const std::string& args) {
  return runShell(glissadeCommand(args));
}

// One value from a SQLite database, read by Python's sqlite3 read-only (another reader, as R or
// pandas would be); "error: ..." if the query fails.
inline std::string sqlValue(const std::string& db, const std::string& query) {
  const auto [code, out] = runShell("/usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('file:" +
                                    db + "?mode=ro', uri=True); print(c.execute(\\\"" + query +
                                    "\\\").fetchone()[0])\" 2>&1");
  return code == 0 ? out.substr(0, out.find('\n')) : "error: " + out;
}

}  // namespace glissade::testing
