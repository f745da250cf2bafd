// `glissade export DB --csv DIR`: the study's record as tidy CSV for R and pandas.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace glissade {

struct ExportOptions {
  std::string db;
  std::string csv_dir;
};

// Writes the CSV files and returns {db, dir, files}.
nlohmann::json exportStudy(const ExportOptions& options);

}  // namespace glissade
