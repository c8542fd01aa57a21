#include "platform/glfw_window.h"

#include "gl/gl.h"  // before GLFW, which would otherwise pull in <GL/gl.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <vector>

#include "platform/glfw_input_event.h"

namespace ps::platform {

struct GlfwWindow::State {
  GLFWwindow* window = nullptr;
  bool compatibility = false;  // the profile the window's context has
  InputHandler* handler = nullptr;
  InputEventSink* sink = nullptr;
  ~State() {
    if (window) glfwDestroyWindow(window);
    glfwTerminate();
  }
};

namespace {

// The hints of the window's context: 3.3, compatibility or core profile.
void contextHints(bool compatibility) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, compatibility ? GLFW_OPENGL_COMPAT_PROFILE : GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, compatibility ? GLFW_FALSE : GLFW_TRUE);
}

class SharedContext final : public gl::ThreadContext {
 public:
  explicit SharedContext(GLFWwindow* window) : window_(window) {}
  ~SharedContext() override { glfwDestroyWindow(window_); }
  bool makeCurrent() override {
    glfwMakeContextCurrent(window_);
    return glfwGetCurrentContext() == window_;
  }
  void release() override { glfwMakeContextCurrent(nullptr); }

 private:
  GLFWwindow* window_;
};

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

// Asks for any context at all, only to tell the user what this machine has
// when 3.3 core was refused: the handout's "neither OpenGL 2.0 nor ARB" check,
// with the actual version in the message.
std::string probeAvailableGl() {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(64, 64, "probe", nullptr, nullptr);
  if (!w) return "no OpenGL context at all (" + lastGlfwError() + ")";
  glfwMakeContextCurrent(w);
  auto version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  auto renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  std::string offered = std::string("OpenGL ") + (version ? version : "?") + " on " + (renderer ? renderer : "?");
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(w);
  return offered;
}

Key translateKey(int key) {
  switch (key) {
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_R: return Key::R;
    case GLFW_KEY_T: return Key::T;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    default: return Key::Unknown;
  }
}

// The window's user pointer is its State, which outlives the callbacks:
// the window is destroyed first.
GlfwWindow::State& stateOf(GLFWwindow* w) { return *static_cast<GlfwWindow::State*>(glfwGetWindowUserPointer(w)); }

void tell(GLFWwindow* w, const InputEvent& e) {
  if (InputEventSink* sink = stateOf(w).sink) sink->onInputEvent(e);
}

MouseButton translateButton(int button) {
  return button == GLFW_MOUSE_BUTTON_RIGHT    ? MouseButton::Right
         : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                                              : MouseButton::Left;
}

// The viewer's handler hears what it acts on; the sink (the UI's input
// queue) hears everything but key repeats, which ImGui makes itself from
// how long a key is held.
void installInputCallbacks(GLFWwindow* w) {
  glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int mods) {
    if (auto* h = stateOf(win).handler) h->onKey(translateKey(key), action != GLFW_RELEASE, action == GLFW_REPEAT);
    if (action != GLFW_REPEAT) tell(win, glfwKeyEvent(key, action == GLFW_PRESS, mods));
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int mods) {
    double x = 0, y = 0;
    glfwGetCursorPos(win, &x, &y);
    if (auto* h = stateOf(win).handler) h->onMouseButton(translateButton(button), action == GLFW_PRESS, x, y);
    tell(win, glfwButtonEvent(button, action == GLFW_PRESS, mods));
  });
  glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) {
    if (auto* h = stateOf(win).handler) h->onCursor(x, y);
    tell(win, glfwPointerEvent(x, y));
  });
  glfwSetCharCallback(w, [](GLFWwindow* win, unsigned codepoint) { tell(win, glfwCharEvent(codepoint)); });
  glfwSetScrollCallback(w, [](GLFWwindow* win, double x, double y) { tell(win, glfwWheelEvent(x, y)); });
  glfwSetWindowFocusCallback(w, [](GLFWwindow* win, int focused) { tell(win, glfwFocusEvent(focused == GLFW_TRUE)); });
  glfwSetCursorEnterCallback(w, [](GLFWwindow* win, int entered) {
    if (entered == GLFW_TRUE) {
      double x = 0, y = 0;
      glfwGetCursorPos(win, &x, &y);
      tell(win, glfwPointerEvent(x, y));
    } else {
      tell(win, glfwPointerLeftEvent());
    }
  });
}

void installWindowCallbacks(GLFWwindow* w) {
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow* win, int width, int height) {
    if (auto* h = stateOf(win).handler) h->onFramebufferResize(width, height);
  });
  glfwSetDropCallback(w, [](GLFWwindow* win, int count, const char** paths) {
    auto* h = stateOf(win).handler;
    if (!h) return;
    // GLFW frees the strings when the callback returns.
    const std::vector<std::string> copies(paths, paths + count);
    double x = 0, y = 0;
    glfwGetCursorPos(win, &x, &y);
    h->onDrop(copies, x, y);
  });
  glfwSetWindowContentScaleCallback(w, [](GLFWwindow* win, float x, float y) {
    if (auto* h = stateOf(win).handler) h->onContentScale(x, y);
  });
}

}  // namespace

Result<GlfwWindow> GlfwWindow::create(const WindowConfig& config) {
  if (glfwInit() != GLFW_TRUE) return fail("cannot open a window: " + lastGlfwError());
  GlfwWindow result;
  result.state_ = std::make_unique<State>();  // from here on State terminates GLFW

  // The compatibility profile first, as the headless context does
  // (egl_context.cpp says why); the core profile where there is none.
  GLFWwindow* w = nullptr;
  for (const bool compatibility : {true, false}) {
    contextHints(compatibility);
    // The scene has its own multisampled target; the window only shows it.
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    w = glfwCreateWindow(config.width, config.height, config.title.c_str(), nullptr, nullptr);
    result.state_->compatibility = compatibility;
    if (w != nullptr) break;
  }
  if (!w) {
    const std::string why = lastGlfwError();
    return fail("ProgrammableShading needs OpenGL 3.3 core; this machine offers " + probeAvailableGl() + " (" +
                why + ")");
  }
  result.state_->window = w;
  glfwMakeContextCurrent(w);
  glfwSwapInterval(1);
  if (auto loaded = gl::loadEntryPoints(gl::ContextKind::Glx); !loaded) return Error{loaded.error()};
  result.info_ = gl::queryContext();
  glfwSetWindowUserPointer(w, result.state_.get());
  installInputCallbacks(w);
  installWindowCallbacks(w);
  return result;
}

GlfwWindow::GlfwWindow(GlfwWindow&&) noexcept = default;
GlfwWindow& GlfwWindow::operator=(GlfwWindow&&) noexcept = default;
GlfwWindow::~GlfwWindow() = default;

void GlfwWindow::setInputHandler(InputHandler* handler) { state_->handler = handler; }
void GlfwWindow::setInputEventSink(InputEventSink* sink) { state_->sink = sink; }
void GlfwWindow::pollEvents() { glfwPollEvents(); }
void GlfwWindow::waitEvents(double timeoutSeconds) {
  if (timeoutSeconds > 0.0) {
    glfwWaitEventsTimeout(timeoutSeconds);
  } else {
    glfwWaitEvents();
  }
}
void GlfwWindow::postEmptyEvent() { glfwPostEmptyEvent(); }
void GlfwWindow::swapBuffers() { glfwSwapBuffers(state_->window); }
bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(state_->window) == GLFW_TRUE; }
void GlfwWindow::requestClose() { glfwSetWindowShouldClose(state_->window, GLFW_TRUE); }
void GlfwWindow::cancelClose() { glfwSetWindowShouldClose(state_->window, GLFW_FALSE); }
void GlfwWindow::hide() { glfwHideWindow(state_->window); }
void GlfwWindow::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(state_->window, &width, &height);
}
GLFWwindow* GlfwWindow::native() const { return state_->window; }

Result<std::unique_ptr<gl::ThreadContext>> GlfwWindow::createSharedContext() const {
  contextHints(state_->compatibility);
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_FOCUSED, GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(1, 1, "ProgrammableShading build thread", nullptr, state_->window);
  // Creating a window may leave its context current; the window's own stays
  // this thread's.
  glfwMakeContextCurrent(state_->window);
  if (w == nullptr) return fail("cannot make a second OpenGL context to build shaders on: " + lastGlfwError());
  return std::unique_ptr<gl::ThreadContext>(std::make_unique<SharedContext>(w));
}
float GlfwWindow::contentScale() const {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(state_->window, &x, &y);
  return std::max(x, y);
}

}  // namespace ps::platform
