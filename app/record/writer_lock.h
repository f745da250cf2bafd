// One writer per study database: a lock file beside it (DB.lock), held with flock(2) for as long
// as a StudyDatabase is open. A second process that opens the database is refused at once with
// the holder's host, process and start time; a holder that died (kill -9, a crash, a power
// loss) holds nothing, since the kernel drops its lock with it, so its study can be resumed.
// Within one process the lock is shared: a second StudyDatabase on the same file (a reader
// beside the writer) takes it again.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace glissade::record {

// Who holds a study database, as its lock file says.
struct WriterLockHolder {
  std::string host;
  long pid = 0;
  std::string since_utc;  // ISO 8601 UTC
};

class WriterLock {
 public:
  // Takes the lock of `database_path` (the file `database_path + ".lock"`, created if needed
  // and never removed) and writes this process into it. Throws RecordError naming the
  // database and the holder if another process holds it, or if the lock file cannot be made.
  WriterLock(const std::string& database_path, const std::string& since_utc);
  ~WriterLock();
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

  // The lock file's path.
  static std::string lockPath(const std::string& database_path);
  // The process holding `database_path` now, if any (the lock is tried and let go at once).
  static std::optional<WriterLockHolder> heldBy(const std::string& database_path);
  // Reads a lock file's holder; empty fields where it says nothing readable.
  static WriterLockHolder readHolder(const std::string& lock_path);

 private:
  struct Held;  // one open, locked lock file
  static std::vector<std::weak_ptr<Held>>& heldByThisProcess();  // under heldMutex()
  static std::mutex& heldMutex();
  std::shared_ptr<Held> held_;
};

}  // namespace glissade::record
