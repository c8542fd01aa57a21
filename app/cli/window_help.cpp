#include "cli/window_help.h"

namespace ps::cli {

std::string windowControlsHelp() {
  return "Window controls, with the pointer over the 3D view:\n"
         "  left-drag    rotate the object (the camera orbits it; the light stays put)\n"
         "  right-drag   zoom\n"
         "  arrow keys   move the camera left, right, up and down\n"
         "  r            reset the camera\n"
         "  t            switch between the plane and the teapot\n"
         "  s            save screenshot.jpg in the current directory\n"
         "  Esc          quit\n"
         "Anywhere in the window:\n"
         "  F11          the 3D view alone over the whole window, and back\n";
}

}  // namespace ps::cli
