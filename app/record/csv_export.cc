#include "record/csv_export.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "record/record_error.h"
#include "record/sqlite_handles.h"
#include "record/study_database.h"

namespace glissade::record {
namespace {

// One exported table: its file and the query whose columns and rows it holds.
struct Table {
  const char* file;
  const char* sql;
};

// The tables, joined to their participant and session so that each file stands alone.
constexpr Table kTables[] = {
    {"participants.csv",
     "SELECT id AS participant, created_utc, note FROM participants ORDER BY created_utc, id"},
    {"sessions.csv",
     "SELECT participant_id AS participant, id AS session, protocol_name, protocol_hash, "
     "started_utc, ended_utc, state FROM sessions ORDER BY id"},
    {"trials.csv",
     "SELECT s.participant_id AS participant, t.session_id AS session, t.id AS trial, t.part, "
     "t.condition, t.mode, t.practice, t.repetition, t.ordinal, t.replaces_trial_id AS "
     "replaces_trial, t.state, t.reason, t.completion_time, t.contacts, t.activations, "
     "t.stuck_time, t.path_length, t.stroop_score, t.started_utc, t.ended_utc, t.started_sim, "
     "t.ended_sim, s.protocol_name AS protocol "
     "FROM trials t JOIN sessions s ON s.id = t.session_id ORDER BY t.id"},
    {"target_times.csv",
     "SELECT s.participant_id AS participant, t.session_id AS session, x.trial_id AS trial, "
     "x.target, x.name, x.time FROM target_times x JOIN trials t ON t.id = x.trial_id "
     "JOIN sessions s ON s.id = t.session_id ORDER BY x.trial_id, x.target"},
    {"events.csv",
     "SELECT s.participant_id AS participant, t.session_id AS session, e.trial_id AS trial, "
     "e.t, e.kind, e.detail FROM events e JOIN trials t ON t.id = e.trial_id "
     "JOIN sessions s ON s.id = t.session_id ORDER BY e.id"},
    {"answers.csv",
     "SELECT s.participant_id AS participant, a.session_id AS session, a.part, a.condition, "
     "a.item, a.value, a.answered_utc FROM answers a JOIN sessions s ON s.id = a.session_id "
     "ORDER BY a.session_id, a.part, a.condition, a.item"},
    {"samples.csv",
     "SELECT s.participant_id AS participant, t.session_id AS session, x.trial_id AS trial, "
     "x.tick, x.t, x.q1, x.q2, x.q3, x.q4, x.q5, x.q6, x.q7, x.q8, "
     "x.user_vx, x.user_vy, x.user_vz, x.user_wx, x.user_wy, x.user_wz, "
     "x.exec_vx, x.exec_vy, x.exec_vz, x.exec_wx, x.exec_wy, x.exec_wz, "
     "x.ee_x, x.ee_y, x.ee_z, x.min_clearance, x.status, x.mode "
     "FROM samples x JOIN trials t ON t.id = x.trial_id JOIN sessions s ON s.id = t.session_id "
     "ORDER BY x.trial_id, x.tick"},
};

// A CSV file being written, through stdio's buffer; errors surface at close().
class CsvWriter {
 public:
  explicit CsvWriter(const std::string& path) : path_(path) {
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ == nullptr) fail("creating the file");
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
  }
  ~CsvWriter() {
    if (file_ != nullptr) std::fclose(file_);
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Starts a field: a comma before all but a row's first.
  void separate(int column) {
    if (column > 0) std::fputc(',', file_);
  }
  void endRow() { std::fputs("\r\n", file_); }

  void text(std::string_view s) {
    if (s.find_first_of(",\"\r\n") == std::string_view::npos) {
      std::fwrite(s.data(), 1, s.size(), file_);
      return;
    }
    // RFC 4180: the field in quotes, a quote inside written twice
    std::fputc('"', file_);
    for (char c : s) {
      if (c == '"') std::fputc('"', file_);
      std::fputc(c, file_);
    }
    std::fputc('"', file_);
  }

  void integer(std::int64_t value) {
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    std::fwrite(digits, 1, end - digits, file_);
  }

  void real(double value) {
    if (std::isinf(value)) {
      std::fputs(value > 0 ? "Inf" : "-Inf", file_);
      return;
    }
    // the shortest digits that read back as the same double
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    std::fwrite(digits, 1, end - digits, file_);
  }

  // Flushes and closes; throws RecordError if any write failed (a full disk shows here).
  void close() {
    const bool failed = std::ferror(file_) != 0;
    const int closed = std::fclose(file_);
    file_ = nullptr;
    if (failed || closed != 0) fail("writing");
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw RecordError(path_, what + ": " + std::strerror(errno));
  }

  std::FILE* file_ = nullptr;
  std::string path_;
};

// Writes the rows of `sql` to `path`, its column names as the header; returns the rows.
std::int64_t writeTable(SqliteConnection& db, const Table& table, const std::string& path) {
  SqliteStatement query(db, table.sql);
  sqlite3_stmt* q = query.get();
  const int columns = sqlite3_column_count(q);
  CsvWriter out(path);
  for (int c = 0; c < columns; ++c) {
    out.separate(c);
    out.text(sqlite3_column_name(q, c));
  }
  out.endRow();
  std::int64_t rows = 0;
  while (query.step(std::string("reading the rows of ") + table.file)) {
    for (int c = 0; c < columns; ++c) {
      out.separate(c);
      switch (sqlite3_column_type(q, c)) {
        case SQLITE_NULL: break;
        case SQLITE_INTEGER: out.integer(sqlite3_column_int64(q, c)); break;
        case SQLITE_FLOAT: out.real(sqlite3_column_double(q, c)); break;
        default:
          out.text(std::string_view(reinterpret_cast<const char*>(sqlite3_column_text(q, c)),
                                    sqlite3_column_bytes(q, c)));
      }
    }
    out.endRow();
    ++rows;
  }
  out.close();
  return rows;
}

}  // namespace

std::vector<CsvFile> exportCsv(const std::string& database_path, const std::string& out_dir) {
  // read-only: an export never changes the record, even by creating a missing file
  SqliteConnection db(database_path, SQLITE_OPEN_READONLY);
  const std::int64_t application_id = queryInteger(db, "PRAGMA application_id", "reading PRAGMA application_id");
  const std::int64_t version = queryInteger(db, "PRAGMA user_version", "reading PRAGMA user_version");
  if (application_id != kApplicationId || version != kSchemaVersion) {
    db.fail(SQLITE_NOTADB, "exporting",
            "not a glissade study database of schema version " + std::to_string(kSchemaVersion) +
                " (application_id " + std::to_string(application_id) + ", user_version " +
                std::to_string(version) + ")");
  }

  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) throw RecordError(out_dir, "creating the directory: " + error.message());

  // one read transaction: every file sees the same snapshot
  db.exec("BEGIN", "starting the export's read transaction");
  std::vector<CsvFile> files;
  for (const Table& table : kTables) {
    const std::string path = (std::filesystem::path(out_dir) / table.file).string();
    files.push_back({path, writeTable(db, table, path)});
  }
  db.exec("COMMIT", "ending the export's read transaction");
  return files;
}

}  // namespace glissade::record
