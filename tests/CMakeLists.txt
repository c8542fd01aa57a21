include(GoogleTest)

# Tests find the repository's files (shaders, images, assets, teapot data)
# through this path and read nothing outside the repository: a user's clone
# stands alone.
set(PS_TEST_DEFINITIONS
  PS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(unit)
add_subdirectory(gl)
add_subdirectory(gui)
add_subdirectory(layers)
add_subdirectory(provenance)
