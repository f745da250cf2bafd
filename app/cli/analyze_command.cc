#include "cli/analyze_command.h"

#include <filesystem>

#include "analysis/study_report.h"
#include "glissade/io/input_error.h"

namespace glissade {

nlohmann::json analyze(const AnalyzeOptions& options) {
  if (options.db.empty()) {
    throw InputError("analyze: DB: (missing): expected the study database to read");
  }
  if (options.out.empty()) {
    throw InputError("analyze: --out: (missing): expected a directory for the report");
  }
  const analysis::StudyReport report = analysis::analyzeStudy(options.db);
  analysis::writeStudyReport(report, options.out);

  // what was found and written, in short
  nlohmann::ordered_json summary;
  summary["database"] = options.db;
  summary["out"] = options.out;
  summary["protocol"] = report.protocol_name;
  summary["participants"] = report.participants;
  summary["sessions"] = report.sessions;
  summary["parts"] = nlohmann::ordered_json::array();
  for (const analysis::PartReport& part : report.parts) {
    int run = 0;
    int skipped = 0;
    for (const analysis::StudyTest& t : part.tests) ++(t.result ? run : skipped);
    summary["parts"].push_back({{"name", part.results.name},
                                {"conditions", part.results.conditions},
                                {"participants", part.results.participants.size()},
                                {"tests", run},
                                {"skipped_tests", skipped}});
  }
  summary["notes"] = report.notes;
  summary["files"] = nlohmann::ordered_json::array();
  for (const std::string& file : analysis::reportFiles(report)) {
    summary["files"].push_back((std::filesystem::path(options.out) / file).string());
  }
  return summary;
}

}  // namespace glissade
