// The inks a Stroop task may use: colour names a display draws unambiguously, with the ink
// each is drawn in (sRGB). Protocols name their colours from this palette.
#pragma once

#include <array>
#include <string_view>

namespace glissade::study {

struct StroopInk {
  std::string_view name;
  float r, g, b;  // sRGB in [0, 1]
};

inline constexpr std::array<StroopInk, 11> kStroopPalette = {{
    {"red", 0.90f, 0.10f, 0.10f},    {"green", 0.10f, 0.70f, 0.15f},
    {"blue", 0.15f, 0.35f, 0.95f},   {"yellow", 0.95f, 0.85f, 0.10f},
    {"orange", 1.00f, 0.55f, 0.00f}, {"purple", 0.60f, 0.20f, 0.80f},
    {"pink", 1.00f, 0.45f, 0.70f},   {"brown", 0.55f, 0.33f, 0.15f},
    {"black", 0.00f, 0.00f, 0.00f},  {"white", 1.00f, 1.00f, 1.00f},
    {"grey", 0.55f, 0.55f, 0.55f},
}};

// The ink named `name`, or nullptr if the palette has none of that name.
inline const StroopInk* findStroopInk(std::string_view name) {
  for (const StroopInk& ink : kStroopPalette) {
    if (ink.name == name) return &ink;
  }
  return nullptr;
}

}  // namespace glissade::study
