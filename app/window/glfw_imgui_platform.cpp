#include "window/glfw_imgui_platform.h"

#include <backends/imgui_impl_glfw.h>

namespace ps::window {

float GlfwImGuiPlatform::contentScale() const { return ImGui_ImplGlfw_GetContentScaleForWindow(window_); }

// true: the backend chains to the callbacks GlfwWindow installed first.
void GlfwImGuiPlatform::init() { ImGui_ImplGlfw_InitForOpenGL(window_, true); }

void GlfwImGuiPlatform::newFrame() { ImGui_ImplGlfw_NewFrame(); }

void GlfwImGuiPlatform::shutdown() { ImGui_ImplGlfw_Shutdown(); }

}  // namespace ps::window
