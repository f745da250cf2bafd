// Which synthetic operator drives a headless run or a synthetic study.
#pragma once

#include <string>

namespace glissade {

// The synthetic operators: the proportional pursuit (synthetic_operator.h, the CI load) and
// the human-like model (human_operator.h).
enum class OperatorKind { kPursuit, kHuman };

// "pursuit" or "human".
const char* toString(OperatorKind kind);
// Sets *kind from its name; returns false (and leaves *kind) for any other name.
bool parseOperatorKind(const std::string& name, OperatorKind* kind);

}  // namespace glissade
