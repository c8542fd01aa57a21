# The layer rules that a compiler cannot check (ps_layer already makes an
# #include of a layer a target does not link fail to build):
#   core-includes  gl, render, watch, shader, uniforms and live include no
#                  GLFW, ImGui or OpenImageIO header, so the core travels to a
#                  machine that has none of them;
#   ui-calls-gl    ui calls no gl* function: it hands intents to the render
#                  layer, which owns every GL object;
#   no-gl-includes io, watch and scene include nothing of GL (GL/, EGL/, gl/,
#                  render/, platform/): image tools, the watcher and the
#                  scene-file reader need no context, and the watcher
#                  touches no GL object;
#   editor-includes the code editor's model (editor) includes no ImGui,
#                  GLFW, GL or OpenImageIO header (nor render/ or
#                  platform/), so the model is tested without a frame and
#                  the view moves to another ImGui without touching it;
#   links          the link closure of each core target holds no glfw, ImGui
#                  or OpenImageIO; that of io, watch and the image commands
#                  (probe, normalmap: CPU only) no GL; that of the
#                  benchmark's layer no glfw, ImGui or OpenImageIO; that of
#                  ui and of ide_bench (the IDE drawn offscreen, which the
#                  binary that travels to the GPU machine carries) no glfw
#                  or OpenImageIO, so only window links GLFW; that of io and the image
#                  commands no OpenImageIO (the program loads it from the
#                  plugin ps_oiio when a file needs it, issue 14); that of
#                  editor nothing but base.
#
# cmake -DAPP_DIR=<app/> -DLINKS_FILE=<target|lib;lib per line> -P check_layers.cmake
# With -DEXPECT=<file>, it passes only if the violations found are exactly
# the lines of that file (the self-test on a fixture tree that breaks every
# rule once), so the checker itself is known to fail when it should.
cmake_minimum_required(VERSION 3.25)

set(violations)

# Appends "<rule>: <path relative to APP_DIR>:<line>: <text>" for each line of
# the folders' sources that matches the regex.
function(scan_folders rule regex)
  foreach(folder IN LISTS ARGN)
    file(GLOB_RECURSE sources LIST_DIRECTORIES false "${APP_DIR}/${folder}/*.h" "${APP_DIR}/${folder}/*.cpp")
    list(SORT sources)
    foreach(source IN LISTS sources)
      # A CMake list splits at ';' and groups at '[' ']', so they are
      # swapped out before the text is cut into lines, and back for the report.
      file(READ "${source}" text)
      string(REPLACE ";" "<semicolon>" text "${text}")
      string(REPLACE "[" "<open>" text "${text}")
      string(REPLACE "]" "<close>" text "${text}")
      string(REPLACE "\n" ";" lines "${text}")
      file(RELATIVE_PATH rel "${APP_DIR}" "${source}")
      set(n 0)
      foreach(line IN LISTS lines)
        math(EXPR n "${n} + 1")
        if(line MATCHES "${regex}")
          string(STRIP "${line}" shown)
          string(REPLACE "<semicolon>" "," shown "${shown}")
          list(APPEND violations "${rule}: ${rel}:${n}: ${shown}")
        endif()
      endforeach()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

set(core gl render watch shader uniforms live)
scan_folders(core-includes "#include[ \t]*[<\"](GLFW/|imgui|OpenImageIO/)" ${core})
scan_folders(ui-calls-gl "(^|[^A-Za-z0-9_:.>])gl[A-Z][A-Za-z0-9_]*[ \t]*\\(" ui)
scan_folders(no-gl-includes "#include[ \t]*[<\"](GL/|EGL/|gl/|render/|platform/)" io watch scene)
scan_folders(editor-includes "#include[ \t]*[<\"](GLFW/|imgui|OpenImageIO/|GL/|EGL/|gl/|render/|platform/)" editor)

# Direct links per target, as CMake resolved them (file(GENERATE) in
# tests/layers/CMakeLists.txt), then each target's closure.
file(STRINGS "${LINKS_FILE}" link_lines)
set(targets)
foreach(line IN LISTS link_lines)
  string(FIND "${line}" "|" bar)
  string(SUBSTRING "${line}" 0 ${bar} target)
  math(EXPR start "${bar} + 1")
  string(SUBSTRING "${line}" ${start} -1 libs)
  string(REGEX REPLACE "\\$<LINK_ONLY:([^>]*)>" "\\1" libs "${libs}")
  set(direct_${target} "${libs}")
  list(APPEND targets "${target}")
endforeach()

function(closure_of target out)
  set(seen)
  set(todo ${direct_${target}})
  while(todo)
    list(POP_FRONT todo lib)
    if(NOT lib IN_LIST seen)
      list(APPEND seen "${lib}")
      if(DEFINED direct_${lib})
        list(APPEND todo ${direct_${lib}})
      endif()
    endif()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()

function(forbid_links targets_ regex what)
  foreach(target IN LISTS targets_)
    if(NOT DEFINED direct_${target})
      list(APPEND violations "links: ${target} is not in ${LINKS_FILE}")
      continue()
    endif()
    closure_of(${target} libs)
    foreach(lib IN LISTS libs)
      if(lib MATCHES "${regex}")
        list(APPEND violations "links: ${target} links ${lib} (${what})")
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

set(window_ui_image "^(glfw|PkgConfig::IMGUI|imgui.*|ps_imgui.*|OpenImageIO::.*|ps_ui|ps_io|ps_platform_glfw)$")
forbid_links("ps_gl;ps_render;ps_watch;ps_shader;ps_uniforms;ps_live" "${window_ui_image}" "the core links no window system, ImGui or image library")
forbid_links("ps_io;ps_watch;ps_scene;ps_image_commands" "^(ps_gl|ps_render|GLEW::GLEW|OpenGL::.*|ps_platform_.*)$" "no GL here")
forbid_links("ps_bench" "${window_ui_image}" "the benchmark travels without them")
forbid_links("ps_ui;ps_ide_bench" "^(glfw|ps_platform_glfw|ps_window|OpenImageIO::.*)$" "the IDE draws headless too: only window links GLFW")
forbid_links("ps_editor" "^(glfw|PkgConfig::IMGUI|imgui.*|ps_imgui.*|OpenImageIO::.*|ps_[a-z_]*ui|ps_io|ps_gl|ps_render|ps_platform_.*|GLEW::GLEW|OpenGL::.*)$"
  "the editor's model draws nothing: no ImGui, window system, GL or image library")
forbid_links("ps_io;ps_image_commands" "^OpenImageIO::.*$" "OpenImageIO is loaded from the plugin ps_oiio, never linked")

if(DEFINED EXPECT)
  file(STRINGS "${EXPECT}" expected)
  list(SORT expected)
  set(found ${violations})
  list(SORT found)
  if(NOT found STREQUAL expected)
    list(JOIN found "\n  " found_text)
    list(JOIN expected "\n  " expected_text)
    message(FATAL_ERROR "the checker found\n  ${found_text}\nbut the fixture breaks exactly\n  ${expected_text}")
  endif()
  list(LENGTH found count)
  message(STATUS "layer checker self-test: all ${count} planted violations found, nothing else")
  return()
endif()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "layer rules broken (app/CMakeLists.txt says why they hold):\n  ${text}")
endif()
list(LENGTH targets count)
message(STATUS "layer rules hold: sources of app/ scanned, link closures of ${count} targets checked")
