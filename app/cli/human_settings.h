// The --human option: NAME=VALUE settings of the human operator model's parameters
// (glissade/sim/human_operator_parameters.h), as used to fit them on a study.
#pragma once

#include <string>
#include <vector>

#include "glissade/sim/human_operator_parameters.h"

namespace glissade {

// Applies each "NAME=VALUE" of `settings` to *params in order; InputError naming the option,
// the setting and what was expected for a malformed one, an unknown name or a bad value.
void applyHumanSettings(const std::vector<std::string>& settings, HumanOperatorParameters* params);

}  // namespace glissade
