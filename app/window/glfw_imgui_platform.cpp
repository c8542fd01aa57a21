#include "window/glfw_imgui_platform.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

#include "platform/glfw_input_event.h"
#include "ui/imgui_input.h"
#include "window/glfw_imgui_keys.h"

namespace ps::window {

namespace {

// GLFW 3.3's clipboard takes any window or none.
const char* clipboardText() { return glfwGetClipboardString(nullptr); }
void setClipboardText(const char* text) { glfwSetClipboardString(nullptr, text); }

void installClipboard(ImGuiIO& io) {
#if IMGUI_VERSION_NUM >= 18700
  (void)io;
  ImGuiPlatformIO& pio = ImGui::GetPlatformIO();
  pio.Platform_GetClipboardTextFn = [](ImGuiContext*) { return clipboardText(); };
  pio.Platform_SetClipboardTextFn = [](ImGuiContext*, const char* text) { setClipboardText(text); };
#else
  io.GetClipboardTextFn = [](void*) { return clipboardText(); };
  io.SetClipboardTextFn = [](void*, const char* text) { setClipboardText(text); };
#endif
}

}  // namespace

GlfwImGuiPlatform::~GlfwImGuiPlatform() { shutdown(); }

void GlfwImGuiPlatform::init() {
  ImGuiIO& io = ImGui::GetIO();
  io.BackendPlatformName = "ProgrammableShading GLFW";
  io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;
  mapImGuiKeys(io);
  installClipboard(io);
  cursors_[ImGuiMouseCursor_Arrow] = glfwCreateStandardCursor(GLFW_ARROW_CURSOR);
  cursors_[ImGuiMouseCursor_TextInput] = glfwCreateStandardCursor(GLFW_IBEAM_CURSOR);
  cursors_[ImGuiMouseCursor_ResizeNS] = glfwCreateStandardCursor(GLFW_VRESIZE_CURSOR);
  cursors_[ImGuiMouseCursor_ResizeEW] = glfwCreateStandardCursor(GLFW_HRESIZE_CURSOR);
  cursors_[ImGuiMouseCursor_Hand] = glfwCreateStandardCursor(GLFW_HAND_CURSOR);
  lastTime_ = glfwGetTime();
  // Where the pointer is before it first moves, so that a click that comes
  // before any motion lands where it is.
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_.native(), &x, &y);
  if (glfwGetWindowAttrib(window_.native(), GLFW_HOVERED) == GLFW_TRUE) queue_.push(platform::glfwPointerEvent(x, y));
  window_.setInputEventSink(this);
  started_ = true;
}

void GlfwImGuiPlatform::onInputEvent(const platform::InputEvent& event) {
  platform::InputEvent e = event;
  if (e.type == platform::InputEvent::Type::Key) {
    e.code = imguiKeyCode(event.code);
    if (e.code == 0) return;  // a key ImGui has no name for
  }
  queue_.push(e);
}

void GlfwImGuiPlatform::newFrame() {
  ImGuiIO& io = ImGui::GetIO();
  GLFWwindow* w = window_.native();
  int width = 0, height = 0, fbWidth = 0, fbHeight = 0;
  glfwGetWindowSize(w, &width, &height);
  glfwGetFramebufferSize(w, &fbWidth, &fbHeight);
  io.DisplaySize = ImVec2(float(width), float(height));
  if (width > 0 && height > 0)
    io.DisplayFramebufferScale = ImVec2(float(fbWidth) / float(width), float(fbHeight) / float(height));
  const double now = glfwGetTime();
  // ImGui asserts a positive step; two frames within a clock tick get a tiny one.
  io.DeltaTime = std::max(float(now - lastTime_), 1e-6f);
  lastTime_ = now;
  ui::applyInputEvents(queue_.takeFrame());
  updateCursor();
}

void GlfwImGuiPlatform::updateCursor() {
  const int wanted = ImGui::GetIO().MouseDrawCursor ? ImGuiMouseCursor_None : ImGui::GetMouseCursor();
  if (wanted == shownCursor_) return;
  shownCursor_ = wanted;
  GLFWwindow* w = window_.native();
  if (wanted == ImGuiMouseCursor_None) {
    glfwSetInputMode(w, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
    return;
  }
  glfwSetInputMode(w, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
  GLFWcursor* shape = wanted >= 0 && std::size_t(wanted) < cursors_.size() ? cursors_[std::size_t(wanted)] : nullptr;
  glfwSetCursor(w, shape != nullptr ? shape : cursors_[ImGuiMouseCursor_Arrow]);
}

void GlfwImGuiPlatform::shutdown() {
  if (!started_) return;
  started_ = false;
  window_.setInputEventSink(nullptr);
  for (GLFWcursor*& c : cursors_) {
    if (c != nullptr) glfwDestroyCursor(c);
    c = nullptr;
  }
  ImGui::GetIO().BackendPlatformName = nullptr;
}

}  // namespace ps::window
