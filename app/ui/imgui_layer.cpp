#include "ui/imgui_layer.h"

#include <imgui.h>
#include <imgui_internal.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <iostream>

#include "ui/layout_file.h"

namespace ps::ui {

ImGuiLayer::ImGuiLayer(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  // ImGui keeps its context in a global of its own (the one global this
  // program accepts: every ImGui call reads it). This object is its only
  // owner, and nothing else creates or destroys one.
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.ConfigFlags |= ImGuiConfigFlags_DockingEnable;
  if (auto file = prepareLayoutFile()) {
    iniFile_ = file->string();
    io.IniFilename = iniFile_.c_str();
  } else {
    io.IniFilename = nullptr;
    std::cerr << "ProgrammableShading: " << file.error() << "\n";
  }
  ImGui::StyleColorsDark();
  // true: the backend chains to the callbacks GlfwWindow installed first.
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();  // writes the layout to imgui.ini
}

void ImGuiLayer::beginFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiLayer::inputQueued() const { return !ImGui::GetCurrentContext()->InputEventsQueue.empty(); }

}  // namespace ps::ui
