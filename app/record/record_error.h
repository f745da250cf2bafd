// The one exception of the study record: a file that cannot be opened, read or written.
#pragma once

#include <stdexcept>
#include <string>

namespace glissade::record {

// A study database or export file that cannot be opened, read or written (read-only file,
// unwritable directory, full disk, not a study database). what() names the file, what was
// being done and SQLite's (or the system's) message, e.g.
// "/data/study.db: committing 100 samples: database or disk is full (SQLITE_FULL)".
// Whatever was committed before the failure stays in the file.
class RecordError : public std::runtime_error {
 public:
  RecordError(const std::string& path, const std::string& message, int code = 0)
      : std::runtime_error(path + ": " + message), path_(path), message_(message), code_(code) {}

  // The file concerned.
  const std::string& path() const { return path_; }
  // what() without the file's name in front.
  const std::string& message() const { return message_; }
  // SQLite's extended result code (SQLITE_FULL, SQLITE_READONLY_DBMOVED, ...), or 0 for a
  // failure outside SQLite. Its primary code is code() & 0xff.
  int code() const { return code_; }

 private:
  std::string path_;
  std::string message_;
  int code_ = 0;
};

}  // namespace glissade::record
