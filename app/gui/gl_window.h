// The desktop platform under the app: the SDL library, a window with its OpenGL 3.3 core
// context (GL loaded through SDL by glad), and Dear ImGui's context with its SDL2 and OpenGL3
// backends. Each is a scope: built in this order, released in the reverse.
#pragma once

#include <SDL.h>

#include <memory>
#include <string>

#include <glad/gl.h>

struct ImGuiContext;

namespace glissade {

// SDL initialised for video and controllers (controller events reach a window without focus);
// throws std::runtime_error if there is no display (only x11 and wayland count, unless
// SDL_VIDEODRIVER names another).
struct SdlLibrary {
  SdlLibrary();
  ~SdlLibrary();
  SdlLibrary(const SdlLibrary&) = delete;
  SdlLibrary& operator=(const SdlLibrary&) = delete;
};

// A window with a current OpenGL 3.3 core context, `msaa` multisamples (0: none; dropped if the
// display refuses them), and the GL functions loaded. Throws std::runtime_error on failure.
struct GlWindow {
  GlWindow(const std::string& title, int width, int height, bool vsync, int msaa);
  // A second window drawn with `shared`'s context (made current on it in turn): same pixel
  // format, same GL objects. It does not own the context.
  GlWindow(const std::string& title, int width, int height, const GlWindow& shared);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  SDL_Window* window = nullptr;
  SDL_GLContext context = nullptr;
  bool owns_context = true;

  // Makes the context current on this window (to draw into it).
  void makeCurrent() const;
};

// True if the current context rasterises in software (Mesa's llvmpipe, softpipe or swrast).
bool softwareRenderer();

// The app's window: `msaa` multisamples, or with msaa < 0, 4 unless the context turns out to
// rasterise in software, where they cost 2.5x (then none).
std::unique_ptr<GlWindow> openWindow(int width, int height, bool vsync, int msaa);

// Dear ImGui's context for the window, with its SDL2 and OpenGL3 backends (no imgui.ini). One
// per window; the last built is current, and makeCurrent() switches to another.
struct ImGuiLayer {
  explicit ImGuiLayer(const GlWindow& window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void makeCurrent() const;

  ImGuiContext* context = nullptr;
};

}  // namespace glissade
