#include "ui/fixed_function_panel.h"

#include <imgui.h>

#include <glm/gtc/type_ptr.hpp>

#include "ui/item_record.h"

namespace ps::ui {

namespace {

bool colour(const char* label, glm::vec3& c) { return item::ColorEdit3(label, glm::value_ptr(c), ImGuiColorEditFlags_Float); }

}  // namespace

bool drawFixedFunctionState(render::SceneParams& params) {
  if (!item::CollapsingHeader("Fixed-function state", ImGuiTreeNodeFlags_DefaultOpen)) return false;
  ImGui::TextWrapped("This shader reads GL's own light and material (gl_LightSource[0], gl_FrontMaterial): "
                     "they come from here.");
  bool changed = false;
  ImGui::PushID("fixed-function");
  render::Material& m = params.material;
  changed |= colour("material ambient", m.ambient);
  changed |= colour("material diffuse", m.diffuse);
  changed |= colour("material specular", m.specular);
  // GL keeps a shininess within [0, 128].
  changed |= item::SliderFloat("shininess", &m.shininess, 0.0f, 128.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
  render::PointLight& l = params.light;
  changed |= item::DragFloat3("light position", glm::value_ptr(l.position), 0.02f);
  changed |= colour("light ambient", l.ambient);
  changed |= colour("light diffuse", l.diffuse);
  changed |= colour("light specular", l.specular);
  if (item::Button("Reset to the defaults")) {
    const render::SceneParams d = render::defaultSceneParams();
    params.material = d.material;
    params.light = d.light;
    changed = true;
  }
  ImGui::PopID();
  return changed;
}

}  // namespace ps::ui
