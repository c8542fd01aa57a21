#pragma once
// One ImGui widget for one uniform element, chosen by the table's widget kind.
#include <vector>

#include "uniforms/uniform_table.h"

namespace ps::ui {

// Edits values[first, first + entry.components); true when the user changed them.
bool drawUniformWidget(const live::UniformEntry& entry, std::vector<double>& values, int element);

}  // namespace ps::ui
