#include "ui/time_panel.h"

#include <imgui.h>

#include <algorithm>

#include "ui/item_record.h"

namespace ps::ui {

bool drawTimeControls(live::TimeControl& time, bool shaderUsesTime) {
  bool changed = false;
  ImGui::PushID("time");
  if (item::Button(time.playing() ? "Pause" : "Play")) {
    time.setPlaying(!time.playing());
    changed = true;
  }
  ImGui::SameLine();
  if (item::Button("Rewind")) {
    time.scrub(time.looping() ? time.loopStart() : 0.0);
    changed = true;
  }
  ImGui::SameLine();
  if (!shaderUsesTime) ImGui::TextDisabled("(no shader reads time)");

  float t = float(time.time());
  const float maxT = time.looping() ? float(time.loopEnd()) : std::max(10.0f, t);
  const float minT = time.looping() ? float(time.loopStart()) : 0.0f;
  if (item::SliderFloat("time (s)", &t, minT, maxT, "%.2f")) {
    time.scrub(t);
    changed = true;
  }
  float speed = float(time.speed());
  if (item::SliderFloat("speed", &speed, -4.0f, 4.0f, "%.2fx")) {
    time.setSpeed(speed);
    changed = true;
  }
  bool loop = time.looping();
  float range[2] = {float(time.loopStart()), float(time.loopEnd())};
  const bool loopToggled = item::Checkbox("loop", &loop);
  ImGui::SameLine();
  const bool rangeEdited = item::DragFloat2("range", range, 0.05f, 0.0f, 3600.0f, "%.2f s");
  if (loopToggled || rangeEdited) {
    time.setLoop(loop, range[0], range[1]);
    changed = true;
  }
  ImGui::PopID();
  return changed;
}

}  // namespace ps::ui
