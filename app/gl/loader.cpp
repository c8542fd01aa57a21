#include "gl/loader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

#include "gl/gl.h"

namespace ps::gl {

Status loadEntryPoints(ContextKind kind) {
  // Core profiles hide the extension string that old GLEW code paths read;
  // glewExperimental makes GLEW load every entry point it can find instead.
  glewExperimental = GL_TRUE;
  const GLenum code = glewInit();
  // GLEW built for GLX asks for a GLX display even when the context is EGL,
  // and reports GLEW_ERROR_NO_GLX_DISPLAY although the GL entry points did
  // load (it resolves them through libGL/glvnd either way).
  const bool eglQuirk = kind == ContextKind::Egl && code == GLEW_ERROR_NO_GLX_DISPLAY;
  if (code != GLEW_OK && !eglQuirk) {
    return fail("could not load OpenGL entry points: " +
                std::string(reinterpret_cast<const char*>(glewGetErrorString(code))));
  }
  if (glCreateShader == nullptr || glGenVertexArrays == nullptr) {
    return fail("OpenGL entry points are missing after loading (glCreateShader or glGenVertexArrays)");
  }
  // glewInit may leave GL_INVALID_ENUM from probing the extension string.
  while (glGetError() != GL_NO_ERROR) {
  }
  return {};
}

ContextInfo queryContext() {
  auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("unknown");
  };
  ContextInfo info;
  info.vendor = str(GL_VENDOR);
  info.renderer = str(GL_RENDERER);
  info.version = str(GL_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &info.major);
  glGetIntegerv(GL_MINOR_VERSION, &info.minor);
  if (info.major == 0) {
    // Contexts older than 3.0 do not know GL_MAJOR_VERSION; parse the string.
    std::sscanf(info.version.c_str(), "%d.%d", &info.major, &info.minor);
  }
  GLint mask = 0;
  if (info.major > 3 || (info.major == 3 && info.minor >= 2)) glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  info.core = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  while (glGetError() != GL_NO_ERROR) {
  }
  return info;
}

std::string describe(const ContextInfo& info) {
  return "OpenGL " + info.version + (info.core ? " (core profile)" : " (compatibility profile)") + " on " +
         info.renderer;
}

bool hasFixedFunctionState() {
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  return (mask & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT) != 0;
}

bool isSoftwareRenderer(std::string_view glRenderer) {
  std::string lower(glRenderer);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  constexpr std::array<std::string_view, 5> kSoftware = {"llvmpipe", "softpipe", "swiftshader", "software rasterizer",
                                                         "swrast"};
  return std::any_of(kSoftware.begin(), kSoftware.end(),
                     [&](std::string_view name) { return lower.find(name) != std::string::npos; });
}

}  // namespace ps::gl
