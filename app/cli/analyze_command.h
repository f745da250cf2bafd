// `glissade analyze`: the report of a user study from its database (thesis 3.3's tables and
// figures, the tests of 1.6 and 3.3), written as Markdown, SVG figures and JSON numbers.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace glissade {

// Arguments of `glissade analyze`.
struct AnalyzeOptions {
  std::string db;   // the study database (SQLite) to read; never written
  std::string out;  // the directory for report.md, stats.json and fig-*.svg; created if needed
};

// Reads the study, writes its report into `options.out` and returns a summary: the database,
// the output directory, per part its conditions, participants and tests run and skipped, and
// the files written. Bad input (no such file, not a study database, no completed trial, an
// output directory that cannot be written) is an InputError.
nlohmann::json analyze(const AnalyzeOptions& options);

}  // namespace glissade
