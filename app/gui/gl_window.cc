#include "gui/gl_window.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include "gui/imgui_sdl_backend.h"

#include <stdexcept>

namespace glissade {

SdlLibrary::SdlLibrary() {
  // a window without focus (under Xvfb, in CI) still gets controller events
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_GAMECONTROLLER | SDL_INIT_JOYSTICK) != 0) {
    throw std::runtime_error(std::string("SDL could not start (is there a display?): ") +
                             SDL_GetError());
  }
  // with no display SDL falls back to drivers that show nothing: say so instead, unless
  // that driver was asked for by name
  const char* driver = SDL_GetCurrentVideoDriver();
  const std::string name = driver != nullptr ? driver : "";
  if (name != "x11" && name != "wayland" && SDL_getenv("SDL_VIDEODRIVER") == nullptr) {
    SDL_Quit();
    throw std::runtime_error("SDL found no display (video driver '" + name +
                             "'): set DISPLAY, run under xvfb-run, or use `glissade run` "
                             "and `glissade render` headless");
  }
}
SdlLibrary::~SdlLibrary() { SDL_Quit(); }

GlWindow::GlWindow(const std::string& title, int width, int height, bool vsync, int msaa) {
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 8);
  SDL_GL_SetAttribute(SDL_GL_MULTISAMPLEBUFFERS, msaa > 0 ? 1 : 0);
  SDL_GL_SetAttribute(SDL_GL_MULTISAMPLESAMPLES, msaa);
  const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
  window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                            height, flags);
  if (window == nullptr) {
    // no multisampling on this display: try without
    SDL_GL_SetAttribute(SDL_GL_MULTISAMPLEBUFFERS, 0);
    SDL_GL_SetAttribute(SDL_GL_MULTISAMPLESAMPLES, 0);
    window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                              height, flags);
  }
  if (window == nullptr) {
    throw std::runtime_error(std::string("SDL could not open a window: ") + SDL_GetError());
  }
  context = SDL_GL_CreateContext(window);
  if (context == nullptr) {
    SDL_DestroyWindow(window);
    throw std::runtime_error(std::string("no OpenGL 3.3 core context: ") + SDL_GetError());
  }
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(SDL_GL_GetProcAddress)) == 0) {
    SDL_GL_DeleteContext(context);
    SDL_DestroyWindow(window);
    throw std::runtime_error("could not load the OpenGL 3.3 functions");
  }
  SDL_GL_SetSwapInterval(vsync ? 1 : 0);
}
GlWindow::GlWindow(const std::string& title, int width, int height, const GlWindow& shared)
    : context(shared.context), owns_context(false) {
  // the attributes set for the first window still hold: the same pixel format
  window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width,
                            height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
  if (window == nullptr) {
    throw std::runtime_error(std::string("SDL could not open a window: ") + SDL_GetError());
  }
  if (SDL_GL_MakeCurrent(window, context) != 0) {
    SDL_DestroyWindow(window);
    throw std::runtime_error(std::string("the OpenGL context cannot draw into a second window: ") +
                             SDL_GetError());
  }
  SDL_GL_SetSwapInterval(0);  // the first window's swap paces the frames
  SDL_GL_MakeCurrent(shared.window, context);
}

GlWindow::~GlWindow() {
  if (owns_context) SDL_GL_DeleteContext(context);
  SDL_DestroyWindow(window);
}

void GlWindow::makeCurrent() const { SDL_GL_MakeCurrent(window, context); }

bool softwareRenderer() {
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string r = renderer != nullptr ? renderer : "";
  return r.find("llvmpipe") != std::string::npos || r.find("softpipe") != std::string::npos ||
         r.find("swrast") != std::string::npos;
}

std::unique_ptr<GlWindow> openWindow(int width, int height, bool vsync, int msaa) {
  auto window = std::make_unique<GlWindow>("glissade", width, height, vsync, msaa < 0 ? 4 : msaa);
  if (msaa < 0 && softwareRenderer()) {
    window.reset();
    window = std::make_unique<GlWindow>("glissade", width, height, vsync, 0);
  }
  return window;
}

ImGuiLayer::ImGuiLayer(const GlWindow& w) {
  IMGUI_CHECKVERSION();
  context = ImGui::CreateContext();
  ImGui::SetCurrentContext(context);  // CreateContext makes only the first context current
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForOpenGL(w.window, w.context);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}
ImGuiLayer::~ImGuiLayer() {
  ImGui::SetCurrentContext(context);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext(context);
}

void ImGuiLayer::makeCurrent() const { ImGui::SetCurrentContext(context); }

}  // namespace glissade
