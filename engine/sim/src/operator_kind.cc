#include "glissade/sim/operator_kind.h"

namespace glissade {

const char* toString(OperatorKind kind) {
  return kind == OperatorKind::kHuman ? "human" : "pursuit";
}

bool parseOperatorKind(const std::string& name, OperatorKind* kind) {
  if (name == "pursuit") {
    *kind = OperatorKind::kPursuit;
  } else if (name == "human") {
    *kind = OperatorKind::kHuman;
  } else {
    return false;
  }
  return true;
}

}  // namespace glissade
