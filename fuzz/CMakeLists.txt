# libFuzzer targets (docs/reliability.md): built only with
# -DSWARMTRACK_FUZZ=ON and clang, in their own tree (`make fuzz`, `make fuzz-smoke`).
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE swarmtrack_lib)
target_compile_options(fuzz_scenario PRIVATE ${SWARMTRACK_FUZZ_FLAGS})
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)

# The CLI's command tree without its main() and without `repro` (whose
# subcommands are the experiment drivers: a library of their own, not input
# parsing, and the slowest part of this tree to build).
file(GLOB SWARMTRACK_FUZZ_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/*.cpp)
list(REMOVE_ITEM SWARMTRACK_FUZZ_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/main.cpp ${PROJECT_SOURCE_DIR}/apps/sweep_mpi.cpp
     ${PROJECT_SOURCE_DIR}/apps/command_repro.cpp)
add_executable(fuzz_cli fuzz_cli.cpp ${SWARMTRACK_FUZZ_APP_SOURCES})
target_include_directories(fuzz_cli PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(fuzz_cli PRIVATE swarmtrack_lib CLI11::CLI11)
target_compile_options(fuzz_cli PRIVATE ${SWARMTRACK_FUZZ_FLAGS})
target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
