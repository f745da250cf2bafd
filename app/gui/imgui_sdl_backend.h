// Dear ImGui's SDL2 backend, whose header is imgui_impl_sdl.h up to ImGui 1.86 (Debian 12) and
// imgui_impl_sdl2.h from 1.87 (Debian 13); its functions are ImGui_ImplSDL2_* in both.
#pragma once

#if __has_include(<imgui_impl_sdl2.h>)
#include <imgui_impl_sdl2.h>
#else
#include <imgui_impl_sdl.h>
#endif
