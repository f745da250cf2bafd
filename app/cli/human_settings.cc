#include "cli/human_settings.h"

#include <cstdlib>

#include "glissade/io/input_error.h"

namespace glissade {

void applyHumanSettings(const std::vector<std::string>& settings, HumanOperatorParameters* params) {
  for (const std::string& s : settings) {
    const std::size_t eq = s.find('=');
    const std::string name = eq == std::string::npos ? s : s.substr(0, eq);
    const std::string text = eq == std::string::npos ? std::string() : s.substr(eq + 1);
    char* end = nullptr;
    const double value = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
    if (eq == std::string::npos || text.empty() || *end != '\0' ||
        !setHumanParameter(params, name, value)) {
      throw InputError("--human: " + s +
                       ": expected NAME=VALUE, NAME a field of HumanOperatorParameters "
                       "(glissade/sim/human_operator_parameters.h) and VALUE >= 0 (a fraction "
                       "<= 1; several_axes 0 or 1)");
    }
  }
}

}  // namespace glissade
