# The libraries a binary asks the dynamic loader for at start (its DT_NEEDED
# entries, read with readelf -d) name none that match FORBID. Starting
# ProgrammableShading must not load OpenImageIO (issue 14: it alone brought
# ~260 libraries and a second of start-up), and ProgrammableShadingBench
# travels without GLFW and OpenImageIO.
#
# cmake -DBINARY=<file> -DFORBID=<regex> [-DEXPECT_MATCH=ON] -P check_needed.cmake
# With EXPECT_MATCH it passes only if some entry does match: run on the
# OpenImageIO plugin, which must name it, it shows the check can fail.
cmake_minimum_required(VERSION 3.25)

find_program(READELF readelf REQUIRED)
execute_process(COMMAND ${READELF} -d "${BINARY}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "readelf -d ${BINARY} failed: ${err}")
endif()
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*\\[[^]\n]*\\]" lines "${dynamic}")
set(needed)
foreach(line IN LISTS lines)
  string(REGEX REPLACE ".*\\[(.*)\\]" "\\1" lib "${line}")
  list(APPEND needed "${lib}")
endforeach()
if(NOT needed)
  message(FATAL_ERROR "${BINARY} has no DT_NEEDED entries: readelf's output was not understood")
endif()
set(matched)
foreach(lib IN LISTS needed)
  if(lib MATCHES "${FORBID}")
    list(APPEND matched "${lib}")
  endif()
endforeach()
list(LENGTH needed count)
list(JOIN needed ", " all)
if(EXPECT_MATCH)
  if(NOT matched)
    message(FATAL_ERROR "${BINARY} names nothing matching ${FORBID} among its ${count} needed libraries (${all}), "
                        "so this check could not see one")
  endif()
  message(STATUS "control: ${BINARY} names ${matched}, as it must")
  return()
endif()
if(matched)
  message(FATAL_ERROR "${BINARY} needs ${matched} at start; the program loads OpenImageIO from its plugin only "
                      "when a file needs it (app/oiio). All ${count}: ${all}")
endif()
message(STATUS "${BINARY}: ${count} needed libraries, none matching ${FORBID}: ${all}")
