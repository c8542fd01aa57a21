#pragma once
// The program drawn while a stage has never compiled: magenta and black
// diagonal stripes, so a broken scene can never be mistaken for a dark one,
// and the window stays usable while the user fixes the shader.
#include <string_view>

namespace ps::live {

std::string_view fallbackVertexShader();
std::string_view fallbackFragmentShader();

}  // namespace ps::live
