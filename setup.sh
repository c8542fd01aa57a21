#!/usr/bin/env bash
# Installs the Debian packages ProgrammableShading needs to build, run and test.
# As root it runs apt-get itself; otherwise it prints the command to run.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config
  # the design card's libraries
  libglfw3-dev libglew-dev libglm-dev libopenimageio-dev libegl-dev libgl-dev
  libcli11-dev nlohmann-json3-dev libtinyobjloader-dev
  # the IDE's fonts, found at their installed paths or through fontconfig (app/ui/font_files.h)
  fonts-roboto-unhinted fonts-croscore libfontconfig-dev
  # Dear ImGui 1.86: the IDE's panels, with its OpenGL 3 backend and std::string helpers
  libimgui-dev
  # PNG and JPEG linked in (app/io); OpenImageIO only in the plugin loaded for other formats
  libpng-dev libjpeg62-turbo-dev
  # OpenImageIO's CMake config names Imath's Python module; without it CMake warns
  python3-imath
  # ... and names OpenImageIO's tools (/usr/bin/iconvert, ...); without them find_package(OpenImageIO) stops
  openimageio-tools
  # Mesa: llvmpipe for GL without a GPU, through EGL or GLX
  libgl1-mesa-dri libegl-mesa0 libglx-mesa0
  # tests: GoogleTest, a virtual X server and synthetic input for the GUI tests
  libgtest-dev libgmock-dev xvfb xauth xdotool
  # window captures in the GUI tests (ImageMagick's import); vim for the watcher's save-style tests
  imagemagick vim
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: these packages are missing; install them with:"
  echo "  sudo apt-get install -y ${missing[*]}"
  exit 1
fi
