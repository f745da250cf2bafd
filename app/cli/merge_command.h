// `glissade merge DB... --out DB`: study databases from several machines or sites (a sharded
// synthetic study, two labs running one protocol) as one new database.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace glissade {

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out;
};

// Writes the new database `out` and returns {out, sources: [{file, participants, sessions,
// trials, samples}], participants, sessions, trials, samples}. Refused before anything is
// written (InputError, or RecordError naming the file): `out` already exists, an input is not
// a study database or is being written, or a participant is in two inputs.
nlohmann::json mergeStudies(const MergeOptions& options);

}  // namespace glissade
