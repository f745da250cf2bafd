// Runs the built glissade binary for CLI tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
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

// Runs a shell command under an X server of its own (xvfb-run -a picks a free display), killed
// after two minutes rather than holding CI; returns the command's exit code and what it printed
// on standard output. The code is the command's own, written by the script that runs it: xvfb-run
// can end with a code of its own after the command (5 when it cannot remove its temporary
// directory, seen once in CI with the command's work done), so its code is not the command's.
// The X authority file and xvfb-run's messages stay in `dir`; when the command did not run to its
// end, the code is -1 and the output ends with xvfb-run's code and messages.
inline std::pair<int, std::string> runUnderXvfb(const std::string& command, const std::string& dir,
                                                const std::string& screen) {
  const std::string script = dir + "/xvfb-command.sh", code_file = dir + "/xvfb-command.code",
                    log = dir + "/xvfb-run.log", authority = dir + "/Xauthority";
  std::filesystem::remove(code_file);
  std::ofstream(authority).close();
  std::ofstream(script) << command << "\necho $? > " << code_file << "\n";
  auto [xvfb_code, out] = runShell("timeout 120 xvfb-run -a -f " + authority + " -e " + log + " -s '-screen 0 " +
                                   screen + "' sh " + script);
  int code = -1;
  if (std::ifstream(code_file) >> code) return {code, out};
  std::ostringstream messages;
  messages << std::ifstream(log).rdbuf();
  return {-1, out + "\n[the command did not end: xvfb-run exited " + std::to_string(xvfb_code) + "; its log: " +
                  messages.str() + "]"};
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
