#include "cli/merge_command.h"

#include <filesystem>
#include <map>

#include "glissade/io/input_error.h"
#include "record/study_database.h"
#include "record/study_query.h"

namespace glissade {

nlohmann::json mergeStudies(const MergeOptions& o) {
  if (o.inputs.empty()) throw InputError("merge: (no database): expected the study databases to merge");
  if (o.out.empty()) throw InputError("--out: (missing): expected the path of the new database");
  if (std::filesystem::exists(o.out)) {
    throw InputError("--out: " + o.out + ": expected a new file (merge writes a new database and "
                     "changes none)");
  }
  // every input read and checked first, so that a refusal writes nothing
  std::map<std::string, std::string> owner;  // participant -> the input that has them
  for (const std::string& input : o.inputs) {
    if (!std::filesystem::is_regular_file(input)) {
      throw InputError(input, 0, "database", input, "an existing study database");
    }
    record::StudyQuery query(input);  // RecordError if it is not a study database
    for (const record::Participant& p : query.participants()) {
      const auto [it, added] = owner.emplace(p.id, input);
      if (!added) {
        throw InputError(input, 0, "participant", p.id,
                         "a participant in one database only (" + it->second +
                             " has them too: the same person, or two sites' ids that clash)");
      }
    }
  }

  nlohmann::json sources = nlohmann::json::array();
  record::MergeCounts total;
  try {
    record::StudyDatabase out(o.out);
    for (const std::string& input : o.inputs) {
      const record::MergeCounts c = out.mergeFrom(input);
      sources.push_back({{"file", input}, {"participants", c.participants}, {"sessions", c.sessions},
                         {"trials", c.trials}, {"samples", c.samples}});
      total.participants += c.participants;
      total.sessions += c.sessions;
      total.trials += c.trials;
      total.samples += c.samples;
    }
  } catch (...) {
    // a half-merged database is worse than none
    for (const char* suffix : {"", "-wal", "-shm", ".lock"}) {
      std::error_code ignored;
      std::filesystem::remove(o.out + suffix, ignored);
    }
    throw;
  }
  return {{"out", o.out},
          {"sources", sources},
          {"participants", total.participants},
          {"sessions", total.sessions},
          {"trials", total.trials},
          {"samples", total.samples}};
}

}  // namespace glissade
