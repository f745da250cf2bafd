// Tidy CSV files of a study database, for R (read.csv) and pandas (read_csv): one row per
// observation, one column per variable, keyed by participant, session and trial.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glissade::record {

// One file written by exportCsv.
struct CsvFile {
  std::string path;
  std::int64_t rows = 0;  // data rows, without the header
};

// Writes participants.csv, sessions.csv, trials.csv, target_times.csv, events.csv, answers.csv
// and samples.csv of the study database `database_path` into `out_dir` (created if missing),
// from one snapshot (a study may go on writing meanwhile), and returns them.
//
// RFC 4180: comma-separated, CRLF line ends, a header row of column names; a text is quoted
// ("...", inner quotes doubled) when it holds a comma, a quote, CR or LF, so that reasons and
// JSON details may hold anything. NULL is an empty field (NA in R, NaN in pandas); numbers are
// written in the shortest form that reads back as the same double (std::to_chars), infinities
// as Inf and -Inf. Rows are in the order they were recorded (by trial id, then tick).
//
// Throws RecordError naming the file that cannot be read (not a study database) or written.
std::vector<CsvFile> exportCsv(const std::string& database_path, const std::string& out_dir);

}  // namespace glissade::record
