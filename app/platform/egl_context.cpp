#include "platform/egl_context.h"

#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace ps::platform {

struct EglContext::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLConfig config = nullptr;
  EGLint profile = 0;  // the profile mask the context was made with
  ~State() {
    if (display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
  }
};

namespace {

struct Made {
  EGLContext context;
  EGLConfig config;
  EGLint profile;
};

EGLContext makeContext(EGLDisplay display, EGLConfig config, EGLint profile, EGLContext share) {
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK, profile, EGL_NONE};
  return eglCreateContext(display, config, share, contextAttribs);
}

class SharedContext final : public gl::ThreadContext {
 public:
  SharedContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~SharedContext() override { eglDestroyContext(display_, context_); }
  bool makeCurrent() override {
    // The bound API is the calling thread's own.
    return eglBindAPI(EGL_OPENGL_API) == EGL_TRUE &&
           eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
  }
  void release() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

// Makes a 3.3+ context (compatibility profile where offered) current on an initialised display, or explains why not.
Result<Made> makeCoreContext(EGLDisplay display) {
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) return fail("the display has no desktop OpenGL API");
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                  EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, configAttribs, &config, 1, &count) != EGL_TRUE || count == 0) {
    // Surfaceless contexts need no config on displays with
    // EGL_KHR_no_config_context; try that before giving up.
    config = EGL_NO_CONFIG_KHR;
  }
  // The compatibility profile first: course shaders written for
  // fixed-function OpenGL (#version 120, gl_ModelViewMatrix, gl_Vertex) then
  // run as written (render/fixed_function.h feeds their state). A driver
  // without one still gives the core profile, and the Log says what such a
  // shader is missing (shader/legacy_builtins.h).
  EGLContext context = EGL_NO_CONTEXT;
  EGLint made = 0;
  for (const EGLint profile : {EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT}) {
    context = makeContext(display, config, profile, EGL_NO_CONTEXT);
    made = profile;
    if (context != EGL_NO_CONTEXT) break;
  }
  if (context == EGL_NO_CONTEXT) return fail("no OpenGL 3.3 core context (EGL error " + std::to_string(eglGetError()) + ")");
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    eglDestroyContext(display, context);
    return fail("cannot make a surfaceless context current (EGL error " + std::to_string(eglGetError()) + ")");
  }
  return Made{context, config, made};
}

struct Attempt {
  EGLDisplay display;
  std::string name;
};

std::vector<Attempt> candidateDisplays() {
  std::vector<Attempt> out;
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (getPlatformDisplay == nullptr) return out;
  if (queryDevices != nullptr) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (queryDevices(16, devices, &count) == EGL_TRUE) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY) out.push_back({d, "EGL device " + std::to_string(i)});
      }
    }
  }
  EGLDisplay surfaceless = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (surfaceless != EGL_NO_DISPLAY) out.push_back({surfaceless, "Mesa surfaceless"});
  return out;
}

}  // namespace

Result<EglContext> EglContext::create() {
  std::string reasons;
  for (const Attempt& attempt : candidateDisplays()) {
    EGLint major = 0, minor = 0;
    if (eglInitialize(attempt.display, &major, &minor) != EGL_TRUE) {
      reasons += "\n  " + attempt.name + ": eglInitialize failed";
      continue;
    }
    auto context = makeCoreContext(attempt.display);
    if (!context) {
      reasons += "\n  " + attempt.name + ": " + context.error();
      eglTerminate(attempt.display);
      continue;
    }
    EglContext result;
    result.state_ = std::make_unique<State>();
    result.state_->display = attempt.display;
    result.state_->context = context->context;
    result.state_->config = context->config;
    result.state_->profile = context->profile;
    result.platform_ = attempt.name;
    if (auto loaded = gl::loadEntryPoints(gl::ContextKind::Egl); !loaded) {
      reasons += "\n  " + attempt.name + ": " + loaded.error();
      continue;  // State's destructor releases this display
    }
    result.info_ = gl::queryContext();
    if (result.info_.major < 3 || (result.info_.major == 3 && result.info_.minor < 3)) {
      reasons += "\n  " + attempt.name + ": needs OpenGL 3.3 core, got " + gl::describe(result.info_);
      continue;
    }
    return result;
  }
  if (reasons.empty()) reasons = "\n  no EGL device and no Mesa surfaceless platform were found";
  return fail("cannot create a headless OpenGL context:" + reasons);
}

Result<std::unique_ptr<gl::ThreadContext>> EglContext::createShared() const {
  EGLContext shared = makeContext(state_->display, state_->config, state_->profile, state_->context);
  if (shared == EGL_NO_CONTEXT)
    return fail("cannot make a second OpenGL context to build shaders on (EGL error " + std::to_string(eglGetError()) +
                ")");
  return std::unique_ptr<gl::ThreadContext>(std::make_unique<SharedContext>(state_->display, shared));
}

EglContext::EglContext(EglContext&&) noexcept = default;
EglContext& EglContext::operator=(EglContext&&) noexcept = default;
EglContext::~EglContext() = default;

}  // namespace ps::platform
