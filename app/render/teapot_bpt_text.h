#pragma once
#include <string_view>

namespace ps::render {

// The Newell teapot in BPT text form, compiled in from assets/teapot.
std::string_view teapotBptText();

}  // namespace ps::render
