#include "cli/export_command.h"

#include <filesystem>

#include "glissade/io/input_error.h"
#include "record/csv_export.h"

namespace glissade {

nlohmann::json exportStudy(const ExportOptions& o) {
  // a missing database would be created empty by SQLite: refuse it here
  if (!std::filesystem::is_regular_file(o.db)) {
    throw InputError(o.db, 0, "DB", o.db, "a study database (glissade study --db)");
  }
  if (o.csv_dir.empty()) throw InputError("--csv: (missing): expected a directory to write");
  nlohmann::json files = nlohmann::json::array();
  for (const record::CsvFile& f : record::exportCsv(o.db, o.csv_dir)) {
    files.push_back({{"path", f.path}, {"rows", f.rows}});
  }
  return {{"db", o.db}, {"dir", o.csv_dir}, {"files", files}};
}

}  // namespace glissade
