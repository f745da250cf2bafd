// stats.json: the study report's numbers at full precision.
#pragma once

#include <string>

#include "analysis/study_report.h"

namespace glissade::analysis {

// The report's numbers as stats.json holds them, at full precision (text of a JSON document).
std::string reportJson(const StudyReport& report);

}  // namespace glissade::analysis
