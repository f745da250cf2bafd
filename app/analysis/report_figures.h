// The figures of a study report (SVG, svg_chart.h): which ones a part gets, their captions and
// their file names, unique within the report.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "analysis/study_report.h"

namespace glissade::analysis {

// The part's figures (study_report.h says which), their file names unique among `used`, which
// receives them.
std::vector<Figure> partFigures(const PartReport& report, std::set<std::string>* used);

}  // namespace glissade::analysis
