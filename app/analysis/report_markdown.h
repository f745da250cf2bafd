// report.md: the study report as Markdown, its figures embedded by their file names.
#pragma once

#include <string>

#include "analysis/study_report.h"

namespace glissade::analysis {

// The report as Markdown: per part the tables of the thesis (3.2, 3.3, Fig. 3.8's numbers), the
// tests, the figures by file name.
std::string reportMarkdown(const StudyReport& report);

}  // namespace glissade::analysis
