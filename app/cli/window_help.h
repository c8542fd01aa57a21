#pragma once
// The window's mouse and key controls, as the top-level --help footer. The
// controls themselves live in app/ui/viewer_controls.cpp, which cli cannot
// see; tests/unit/test_cli.cpp holds the two lists to each other.
#include <string>

namespace ps::cli {

std::string windowControlsHelp();

}  // namespace ps::cli
