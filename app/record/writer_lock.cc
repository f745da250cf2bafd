#include "record/writer_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "record/record_error.h"

namespace glissade::record {

std::string WriterLock::lockPath(const std::string& database_path) {
  return database_path + ".lock";
}

WriterLockHolder WriterLock::readHolder(const std::string& lock_path) {
  // "host HOST\npid PID\nsince UTC\n"
  WriterLockHolder holder;
  std::ifstream in(lock_path);
  std::string key, value;
  while (in >> key && std::getline(in >> std::ws, value)) {
    if (key == "host") holder.host = value;
    else if (key == "since") holder.since_utc = value;
    else if (key == "pid") holder.pid = std::strtol(value.c_str(), nullptr, 10);
  }
  return holder;
}

// The lock files this process holds, by file identity: one flock per file and process.
struct WriterLock::Held {
  int fd = -1;
  pid_t owner = 0;  // a forked child inherits the list, not the right to share the lock
  dev_t device = 0;
  ino_t inode = 0;
  ~Held() {
    if (fd >= 0) ::close(fd);  // drops the lock; the file stays (removing it would race)
  }
};

std::vector<std::weak_ptr<WriterLock::Held>>& WriterLock::heldByThisProcess() {
  static std::vector<std::weak_ptr<Held>> held;
  return held;
}

std::mutex& WriterLock::heldMutex() {
  static std::mutex mutex;
  return mutex;
}

std::optional<WriterLockHolder> WriterLock::heldBy(const std::string& database_path) {
  const std::string path = lockPath(database_path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;  // never opened for writing, or its directory is elsewhere
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  if (!held) return std::nullopt;
  return readHolder(path);
}

WriterLock::WriterLock(const std::string& database_path, const std::string& since_utc) {
  const std::string path = lockPath(database_path);
  // read-only is enough for flock: a lock file another user made still locks
  int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  const bool writable = fd >= 0;
  if (fd < 0 && errno == EACCES) fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw RecordError(database_path, "creating its lock file " + path + ": " +
                                         std::strerror(errno));
  }
  struct stat st {};
  ::fstat(fd, &st);
  // already held by this process: shared (the mutex keeps two threads from both locking)
  const std::lock_guard<std::mutex> guard(heldMutex());
  for (const std::weak_ptr<Held>& weak : heldByThisProcess()) {
    if (std::shared_ptr<Held> held = weak.lock()) {
      if (held->owner == ::getpid() && held->device == st.st_dev && held->inode == st.st_ino) {
        ::close(fd);
        held_ = held;
        return;
      }
    }
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error != EWOULDBLOCK) {
      throw RecordError(database_path, "locking " + path + ": " + std::strerror(error));
    }
    const WriterLockHolder h = readHolder(path);
    const std::string who =
        h.pid > 0 ? "process " + std::to_string(h.pid) + " on " + (h.host.empty() ? "?" : h.host) +
                        ", since " + (h.since_utc.empty() ? "?" : h.since_utc)
                  : "a process that has not said who it is";
    throw RecordError(database_path,
                      "in use by another glissade (" + who + ", " + path +
                          "): one writer per study database; wait for it to end, or give this "
                          "run a database of its own (--db)");
  }
  auto held = std::make_shared<Held>();
  held->fd = fd;
  held->owner = ::getpid();
  held->device = st.st_dev;
  held->inode = st.st_ino;
  if (writable) {
    // this process, for the next one that finds the lock taken
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::ostringstream text;
    text << "host " << host << "\npid " << ::getpid() << "\nsince " << since_utc << "\n";
    const std::string bytes = text.str();
    if (::ftruncate(fd, 0) != 0 ||
        ::pwrite(fd, bytes.data(), bytes.size(), 0) != static_cast<ssize_t>(bytes.size())) {
      throw RecordError(database_path,
                        "writing its lock file " + path + ": " + std::strerror(errno));
    }
  }
  std::vector<std::weak_ptr<Held>>& list = heldByThisProcess();
  std::erase_if(list, [](const std::weak_ptr<Held>& w) { return w.expired(); });
  list.push_back(held);
  held_ = std::move(held);
}

WriterLock::~WriterLock() = default;

}  // namespace glissade::record
