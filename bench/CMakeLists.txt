file(GLOB SWARMTRACK_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${SWARMTRACK_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE swarmtrack_lib benchmark::benchmark swarmtrack_warnings)
  # Benchmarks that load a scenario read it from the source tree.
  target_compile_definitions(${name} PRIVATE SWARMTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
