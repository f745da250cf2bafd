// summary.json: what a run achieved, shared by `glissade run` and `glissade gui --out`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "glissade/sim/simulation.h"

namespace glissade {

// The task, contact and timing figures of a simulation so far; `wall_s` is the wall-clock time
// it took [s] (for the real-time factor).
nlohmann::json summarize(Simulation& sim, double wall_s);

// Writes `j` to `path`; throws InputError if the file cannot be written.
void writeJson(const std::string& path, const nlohmann::json& j);

// Creates `dir` (and its parents); throws InputError if it cannot.
void makeDirectory(const std::string& dir);

}  // namespace glissade
