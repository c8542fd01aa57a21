# The live layer's files: watching them (inotify, polling), reading and
# writing them atomically, content hashes, the editor's buffer. No GL: the
# watcher hands changed paths to the render thread and touches no GL object.
file(GLOB PS_WATCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_watch STATIC ${PS_WATCH_SOURCES})
ps_layer(ps_watch watch)
find_package(Threads REQUIRED)
target_link_libraries(ps_watch PUBLIC ps_base Threads::Threads)
