cmake_minimum_required(VERSION 3.25)
project(ProgrammableShading VERSION 0.1.0 DESCRIPTION "Live GLSL shader-authoring IDE" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# Every dependency comes from Debian's archive (setup.sh installs them by
# package name); the teapot's patches are data, with a note on where they
# came from (assets/teapot/README.md).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(GLEW REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
# OpenImageIO only for the plugin app/oiio (loaded at run time when a file
# needs it) and for the tests that compare the small codecs with it.
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO config lists /usr/include/opencv4 among its include
# directories although OpenCV's headers are an optional extra; CMake refuses a
# missing include path, so keep only the directories that exist.
get_target_property(_ps_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_ps_oiio_existing)
foreach(_dir IN LISTS _ps_oiio_includes)
  if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
    list(APPEND _ps_oiio_existing "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_ps_oiio_existing}")
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Wavefront OBJ meshes (--mesh FILE.obj): Debian's libtinyobjloader-dev.
find_package(tinyobjloader REQUIRED)
# The IDE's fonts come from Debian's font packages; fontconfig finds them
# where the packages' paths do not (ui/font_files.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
# Dear ImGui is Debian's libimgui-dev (1.86): its libimgui.a holds the core,
# the std::string helpers (imgui_stdlib) and the OpenGL 3 backend, whose
# header is under backends/. What 1.86 lacks we write: the input queue
# (platform/input_queue.h), the layout (ui/panel_layout.h), the code editor
# (app/editor) and the item map's records (ui/item_record.h). Debian's
# library is built with ImGui's default imconfig.h, so nothing here may
# define an ImGui configuration macro: the headers would no longer describe
# the library's structures.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(ps_imgui INTERFACE)
target_link_libraries(ps_imgui INTERFACE PkgConfig::IMGUI ${CMAKE_DL_LIBS})

option(PS_BUILD_TESTS "Build the test suite" ON)
# Sanitizers for everything built, ours and vendored: a memory error or
# undefined behaviour stops the test that ran into it (tools/sanitizer-check).
option(PS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The libFuzzer targets of tests/fuzz, built with the same sanitizers and
# coverage for libFuzzer in every library they link (tools/fuzz-check).
option(PS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(PS_SANITIZE OR PS_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's flow analysis misreads the sanitizers' instrumentation and warns
  # of uninitialised members deep in libstdc++ (std::regex's std::function);
  # the plain build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(PS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings are errors for our own targets only; third-party headers are
# included as SYSTEM by their imported targets, so they do not trip -Werror.
function(ps_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()

# Each app/ folder is one target, and a target sees only the headers of the
# targets it links. There is no include root for all of app/: each folder is
# exposed through a root of its own (build/layers/<target>/<folder> links to
# app/<folder>), so #include "gl/program.h" compiles only in a target that
# links ps_gl, and a layer that reaches up or sideways fails to build instead
# of quietly coupling the two. tests/layers checks the rules a compiler cannot
# (no GLFW, ImGui or OpenImageIO in the core; no gl* calls in ui).
function(ps_layer target folder)
  set(root "${PROJECT_BINARY_DIR}/layers/${target}")
  if(NOT EXISTS "${root}/${folder}")
    file(MAKE_DIRECTORY "${root}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/app/${folder}" "${root}/${folder}" SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE "${root}")
  else()
    target_include_directories(${target} PUBLIC "${root}")
    ps_target_warnings(${target})
  endif()
endfunction()

# Where the program looks for shaders/ and images/ when a relative path is not
# found in the current directory: the source tree (for a build) and the
# install prefix (for an installed copy).
set(PS_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/ProgrammableShading")

add_subdirectory(app)

if(PS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(PS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# scenes/ for File > Examples; their paths reach ../shaders, ../images and
# ../assets/meshes, so the installed folder keeps the same layout.
install(DIRECTORY shaders images scenes DESTINATION ${PS_INSTALL_DATADIR})
install(DIRECTORY assets/meshes DESTINATION ${PS_INSTALL_DATADIR}/assets)
