// RAII over SQLite's C API: a connection (sqlite3*), a prepared statement (sqlite3_stmt*) and a
// transaction, with every failure turned into a RecordError that names the file.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "record/record_error.h"

namespace glissade::record {

// Returns SQLite's name for a result code, e.g. "SQLITE_FULL" (the primary code's name for an
// extended code), or "SQLITE error N" for one without a name here.
std::string sqliteCodeName(int code);

// An open database connection, closed by the destructor.
class SqliteConnection {
 public:
  // Opens `path` with sqlite3_open_v2's `flags` (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
  // or SQLITE_OPEN_READONLY), extended result codes on; throws RecordError naming the file when
  // SQLite cannot open it (SQLITE_CANTOPEN for a missing or unwritable directory).
  SqliteConnection(const std::string& path, int flags);
  ~SqliteConnection();
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;

  sqlite3* get() const { return db_; }
  const std::string& path() const { return path_; }

  // Runs `sql` (one or more statements, their rows ignored); throws RecordError saying `what`.
  // (Every `what` is a view, turned into a string only on failure: no allocation per call.)
  void exec(const char* sql, std::string_view what);
  // Throws RecordError for result `code` of doing `what`, with SQLite's message.
  [[noreturn]] void fail(int code, std::string_view what) const;
  // Throws RecordError for result `code` of doing `what`, with `message`.
  [[noreturn]] void fail(int code, std::string_view what, const std::string& message) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

// A prepared statement, finalized by the destructor. Parameters are numbered from 1, result
// columns from 0, as in SQLite. Text is bound without a copy (SQLITE_STATIC): it must stay
// valid until the statement is reset, which run() and reset() do.
class SqliteStatement {
 public:
  // Prepares `sql` (one statement) once, for repeated use; throws RecordError.
  SqliteStatement(SqliteConnection& db, const char* sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  void bind(int index, double value);
  void bind(int index, std::int64_t value);
  void bind(int index, int value) { bind(index, static_cast<std::int64_t>(value)); }
  void bind(int index, std::string_view text);
  void bind(int index, const char* text) { bind(index, std::string_view(text)); }
  void bind(int index, const std::string& text) { bind(index, std::string_view(text)); }
  void bind(int index, const std::optional<double>& value);
  void bindNull(int index);

  // Steps once: true when a result row is ready, false when the statement is done; throws
  // RecordError (saying `what`) on failure, and then the statement is reset.
  bool step(std::string_view what);
  // Steps a statement that returns no rows to completion, then resets it and clears its
  // bindings; throws RecordError saying `what`.
  void run(std::string_view what);
  // Resets the statement for new bindings and clears the old ones.
  void reset();

  bool isNull(int column) const;
  double columnDouble(int column) const;
  std::int64_t columnInt(int column) const;
  std::string columnText(int column) const;
  std::optional<double> columnOptionalDouble(int column) const;
  std::optional<std::int64_t> columnOptionalInt(int column) const;

  sqlite3_stmt* get() const { return stmt_; }

 private:
  SqliteConnection* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

// The integer in the first column of the first row that `sql` answers (a count, a pragma), 0
// when it answers no row; throws RecordError saying `what` on failure.
std::int64_t queryInteger(SqliteConnection& db, const std::string& sql, std::string_view what);

// A write transaction (BEGIN IMMEDIATE: the write lock is taken at once, so a busy database
// fails here rather than half-way), rolled back by the destructor unless committed.
class SqliteTransaction {
 public:
  SqliteTransaction(SqliteConnection& db, std::string_view what);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;

  // Commits; throws RecordError (and the destructor then rolls back).
  void commit();

 private:
  SqliteConnection* db_ = nullptr;
  std::string what_;
  bool open_ = false;
};

}  // namespace glissade::record
