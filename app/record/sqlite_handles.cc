#include "record/sqlite_handles.h"

namespace glissade::record {

std::string sqliteCodeName(int code) {
  switch (code & 0xff) {
    case SQLITE_ERROR: return "SQLITE_ERROR";
    case SQLITE_PERM: return "SQLITE_PERM";
    case SQLITE_BUSY: return "SQLITE_BUSY";
    case SQLITE_LOCKED: return "SQLITE_LOCKED";
    case SQLITE_NOMEM: return "SQLITE_NOMEM";
    case SQLITE_READONLY: return "SQLITE_READONLY";
    case SQLITE_IOERR: return "SQLITE_IOERR";
    case SQLITE_CORRUPT: return "SQLITE_CORRUPT";
    case SQLITE_FULL: return "SQLITE_FULL";
    case SQLITE_CANTOPEN: return "SQLITE_CANTOPEN";
    case SQLITE_PROTOCOL: return "SQLITE_PROTOCOL";
    case SQLITE_SCHEMA: return "SQLITE_SCHEMA";
    case SQLITE_CONSTRAINT: return "SQLITE_CONSTRAINT";
    case SQLITE_MISMATCH: return "SQLITE_MISMATCH";
    case SQLITE_NOTADB: return "SQLITE_NOTADB";
    default: return "SQLITE error " + std::to_string(code);
  }
}

SqliteConnection::SqliteConnection(const std::string& path, int flags) : path_(path) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_EXRESCODE, nullptr);
  if (rc != SQLITE_OK) {
    // sqlite3_open_v2 hands out a connection even on failure, for its message
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordError(path, "opening the database: " + message + " (" + sqliteCodeName(rc) + ")",
                      rc);
  }
}

SqliteConnection::~SqliteConnection() {
  // close_v2 waits for statements still open (an owner's members are destroyed in reverse)
  sqlite3_close_v2(db_);
}

void SqliteConnection::exec(const char* sql, std::string_view what) {
  const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) fail(rc, what);
}

void SqliteConnection::fail(int code, std::string_view what) const {
  // the connection's message belongs to its last call; a code of our own gets its own text
  const bool same = sqlite3_extended_errcode(db_) == code;
  fail(code, what, same ? sqlite3_errmsg(db_) : sqlite3_errstr(code));
}

void SqliteConnection::fail(int code, std::string_view what, const std::string& message) const {
  throw RecordError(path_,
                    std::string(what) + ": " + message + " (" + sqliteCodeName(code) + ")", code);
}

SqliteStatement::SqliteStatement(SqliteConnection& db, const char* sql) : db_(&db) {
  const int rc = sqlite3_prepare_v3(db.get(), sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr);
  if (rc != SQLITE_OK) db.fail(rc, std::string("preparing \"") + sql + "\"");
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

void SqliteStatement::bind(int index, double value) {
  const int rc = sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) db_->fail(rc, "binding parameter " + std::to_string(index));
}

void SqliteStatement::bind(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) db_->fail(rc, "binding parameter " + std::to_string(index));
}

void SqliteStatement::bind(int index, std::string_view text) {
  // a view's data may be null when empty, which SQLite would store as NULL
  const char* data = text.data() != nullptr ? text.data() : "";
  const int size = static_cast<int>(text.size());
  const int rc = sqlite3_bind_text(stmt_, index, data, size, SQLITE_STATIC);
  if (rc != SQLITE_OK) db_->fail(rc, "binding parameter " + std::to_string(index));
}

void SqliteStatement::bind(int index, const std::optional<double>& value) {
  if (value) {
    bind(index, *value);
  } else {
    bindNull(index);
  }
}

void SqliteStatement::bindNull(int index) {
  const int rc = sqlite3_bind_null(stmt_, index);
  if (rc != SQLITE_OK) db_->fail(rc, "binding parameter " + std::to_string(index));
}

bool SqliteStatement::step(std::string_view what) {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  // the message is taken before the reset, so that it is the failing step's
  const int code = sqlite3_extended_errcode(db_->get());
  const std::string message = sqlite3_errmsg(db_->get());
  reset();
  db_->fail(code != SQLITE_OK ? code : rc, what, message);
}

void SqliteStatement::run(std::string_view what) {
  while (step(what)) {
  }
  reset();
}

void SqliteStatement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t queryInteger(SqliteConnection& db, const std::string& sql, std::string_view what) {
  SqliteStatement q(db, sql.c_str());
  const std::int64_t value = q.step(what) ? q.columnInt(0) : 0;
  q.reset();
  return value;
}

bool SqliteStatement::isNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

double SqliteStatement::columnDouble(int column) const {
  return sqlite3_column_double(stmt_, column);
}

std::int64_t SqliteStatement::columnInt(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

std::string SqliteStatement::columnText(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  const int size = sqlite3_column_bytes(stmt_, column);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text), size) : std::string();
}

std::optional<double> SqliteStatement::columnOptionalDouble(int column) const {
  if (isNull(column)) return std::nullopt;
  return columnDouble(column);
}

std::optional<std::int64_t> SqliteStatement::columnOptionalInt(int column) const {
  if (isNull(column)) return std::nullopt;
  return columnInt(column);
}

SqliteTransaction::SqliteTransaction(SqliteConnection& db, std::string_view what)
    : db_(&db), what_(what) {
  db.exec("BEGIN IMMEDIATE", "starting a transaction for " + what_);
  open_ = true;
}

SqliteTransaction::~SqliteTransaction() {
  // a failed statement may already have rolled SQLite's transaction back
  if (open_ && sqlite3_get_autocommit(db_->get()) == 0) {
    sqlite3_exec(db_->get(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

void SqliteTransaction::commit() {
  db_->exec("COMMIT", "committing " + what_);
  open_ = false;
}

}  // namespace glissade::record
