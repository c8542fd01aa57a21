#pragma once
// Loading GL entry points with GLEW, once a context is current, and asking the
// context what it is. Window and headless platforms both come through here.
#include <string>
#include <string_view>

#include "base/result.h"

namespace ps::gl {

enum class ContextKind { Glx, Egl };

struct ContextInfo {
  std::string vendor;
  std::string renderer;
  std::string version;
  int major = 0;
  int minor = 0;
  bool core = false;
};

// Loads the entry points for the current context.
Status loadEntryPoints(ContextKind kind);

ContextInfo queryContext();

// True when the current context is a compatibility-profile one, which keeps
// the fixed-function state that course shaders read (render/fixed_function.h).
bool hasFixedFunctionState();

// Mesa's llvmpipe and softpipe, SwiftShader, and the like, by GL_RENDERER:
// a renderer whose frames and compiles run on the CPU.
bool isSoftwareRenderer(std::string_view glRenderer);

// "OpenGL 4.5 (Core Profile) Mesa 22.3.6 on llvmpipe (LLVM 15.0.6, 256 bits)"
std::string describe(const ContextInfo& info);

}  // namespace ps::gl
