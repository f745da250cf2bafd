// A sweep run in shards (`stress --shard K/N --json`, one file each) put back together: the
// merged report is the one the unsharded sweep gives, counts, worst cases and the first
// violating episodes alike (`stress --merge A.json B.json ...`).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stress/stress_sweep.h"

namespace glissade {

// Reads a report that stressJson wrote; throws InputError naming `file` and the field that is
// missing or malformed.
StressReport stressFromJson(const nlohmann::json& json, const std::string& file);

// Reads a report file (stressFromJson of its JSON); InputError naming the file.
StressReport readStressFile(const std::string& path);

// Merges shards of one sweep: the same seed, episode length, dynamics and modes, episode ranges
// that neither overlap nor leave a gap. InputError naming the files that disagree, or the
// missing episodes. `files` names each report, for the errors.
StressReport mergeStress(const std::vector<StressReport>& shards, const std::vector<std::string>& files);

}  // namespace glissade
