#pragma once
// The UI's widgets, each told to the item map (ui/item_map.h) as it is
// drawn, so that GUI tests find a button by its label. ImGui can report
// every item to a "test engine" hook, but only when the library is built
// with IMGUI_ENABLE_TEST_ENGINE, and Debian's is not; so the panels call
// these instead of ImGui's own: item::Button("Save") is ImGui::Button and
// then a record of the item just drawn. With no map (PS_UI_MAP unset) a
// record is one pointer test.
//
// Only widgets a user clicks or types into are here; text, layout and
// windows are not (the map lists windows itself).
#include <imgui.h>

#include <utility>

namespace ps::ui {

// Where the records go: the item map, reached through io.UserData so that
// no panel needs to be handed it.
class ItemRecorder {
 public:
  virtual ~ItemRecorder() = default;
  // The last item drawn, labelled `label` as the call wrote it ("Save###x").
  virtual void recordLastItem(const char* label) = 0;
  // A menu or combo that is open, whose own place ImGui forgets once its
  // popup begins: the place it had the frame before stands.
  virtual void recordAgain(const char* label) = 0;
};

namespace item {

namespace detail {
inline ItemRecorder* recorder() { return static_cast<ItemRecorder*>(ImGui::GetIO().UserData); }
inline void record(const char* label) {
  if (ItemRecorder* r = recorder()) r->recordLastItem(label);
}
// For the calls that begin a popup when they return true.
inline bool recordOpening(bool open, const char* label) {
  if (ItemRecorder* r = recorder()) open ? r->recordAgain(label) : r->recordLastItem(label);
  return open;
}
}  // namespace detail

#define PS_ITEM_RECORDED(name)                                            \
  template <typename... Args>                                           \
  auto name(const char* label, Args&&... args) {                        \
    auto result = ImGui::name(label, std::forward<Args>(args)...);      \
    detail::record(label);                                              \
    return result;                                                      \
  }
PS_ITEM_RECORDED(Button)
PS_ITEM_RECORDED(SmallButton)
PS_ITEM_RECORDED(InvisibleButton)
PS_ITEM_RECORDED(RadioButton)
PS_ITEM_RECORDED(Checkbox)
PS_ITEM_RECORDED(MenuItem)
PS_ITEM_RECORDED(Selectable)
PS_ITEM_RECORDED(CollapsingHeader)
PS_ITEM_RECORDED(BeginTabItem)
PS_ITEM_RECORDED(InputText)
PS_ITEM_RECORDED(InputTextWithHint)
PS_ITEM_RECORDED(InputTextMultiline)
PS_ITEM_RECORDED(InputInt)
PS_ITEM_RECORDED(InputDouble)
PS_ITEM_RECORDED(SliderFloat)
PS_ITEM_RECORDED(SliderInt)
PS_ITEM_RECORDED(SliderScalarN)
PS_ITEM_RECORDED(DragFloat2)
PS_ITEM_RECORDED(DragFloat3)
PS_ITEM_RECORDED(DragScalarN)
PS_ITEM_RECORDED(ColorEdit3)
PS_ITEM_RECORDED(ColorEdit4)
#undef PS_ITEM_RECORDED

template <typename... Args>
bool BeginMenu(const char* label, Args&&... args) {
  return detail::recordOpening(ImGui::BeginMenu(label, std::forward<Args>(args)...), label);
}
template <typename... Args>
bool BeginCombo(const char* label, Args&&... args) {
  return detail::recordOpening(ImGui::BeginCombo(label, std::forward<Args>(args)...), label);
}

}  // namespace item

}  // namespace ps::ui
