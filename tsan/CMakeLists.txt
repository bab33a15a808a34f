# The threaded paths under ThreadSanitizer (docs/reliability.md): built only
# with -DSWARMTRACK_TSAN=ON and clang, in build/tsan (`make tsan`).
add_executable(tsan_threads tsan_threads.cpp)
target_link_libraries(tsan_threads PRIVATE swarmtrack_lib swarmtrack_warnings)
target_compile_definitions(tsan_threads PRIVATE SWARMTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
