// Text helpers shared by the tests that edit a known-good file into a bad one.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace glissade::testing {

// `text` with the first occurrence of `from` replaced by `to`; a test failure if there is none.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  return text.replace(at, from.size(), to);
}

}  // namespace glissade::testing
