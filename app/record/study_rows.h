// Reading trials and sessions from query rows: the column lists and their readers, shared by
// the database (study_database.h) and the read-only queries (study_query.h).
#pragma once

#include "record/sqlite_handles.h"
#include "record/study_database.h"

namespace glissade::record {

// The columns readTrial reads, table-qualified so that they also serve in joins.
extern const char* const kTrialColumns;
// The columns readSession reads.
extern const char* const kSessionColumns;

// The trial in the row's columns kTrialColumns, starting at column `first`.
Trial readTrial(const SqliteStatement& q, int first = 0);
// The session in the row's columns kSessionColumns.
Session readSession(const SqliteStatement& q);

}  // namespace glissade::record
