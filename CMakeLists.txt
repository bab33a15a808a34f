cmake_minimum_required(VERSION 3.25)
project(swarmtrack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SWARMTRACK_WERROR "Treat warnings as errors" ON)
option(SWARMTRACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARMTRACK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWARMTRACK_BUILD_BENCH "Build the Google Benchmark programs" ON)
# `swarmtrack view` and its browser test (viewer/, docs/viewer.md); needs node and npm.
option(SWARMTRACK_BUILD_VIEWER "Build the browser viewer for `swarmtrack view` (needs node and npm)" ON)
# `mpirun -n K swarmtrack sweep ...` (docs/cluster.md). On when an MPI library is found.
option(SWARMTRACK_WITH_MPI "Build the sweep's MPI backend (needs an MPI library, e.g. Debian's libopenmpi-dev)" ON)

# libFuzzer targets (fuzz/): a clang tree of its own, `make fuzz` / `make fuzz-smoke`.
option(SWARMTRACK_FUZZ "Build the libFuzzer targets with ASan+UBSan (clang only; its own build tree)" OFF)

# ThreadSanitizer of the threaded paths (tsan/, `make tsan`): clang with LLVM's libomp, its own tree.
option(SWARMTRACK_TSAN "Build tsan_threads with ThreadSanitizer (clang and libomp-14-dev; its own build tree)" OFF)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The interpreter for plots and oracle tests: Debian's, which sees Debian's numpy/scipy/sklearn.
set(SWARMTRACK_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with numpy, scipy, scikit-learn, matplotlib")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(ompl QUIET)
if(SWARMTRACK_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "swarmtrack: no MPI found; `sweep` runs on threads and shards only")
  endif()
endif()

add_library(swarmtrack_warnings INTERFACE)
target_compile_options(swarmtrack_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC PR 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(SWARMTRACK_WERROR)
  target_compile_options(swarmtrack_warnings INTERFACE -Werror)
endif()
# errno is never read; letting the compiler drop it allows vectorised log/exp (libmvec).
add_compile_options(-fno-math-errno)
# No fused multiply-add unless written: the AVX clones of the scans (receivers,
# neighbours, collisions) then compute exactly what the baseline code does.
# The two -ffast-math kernels below keep contraction (their flag comes later).
add_compile_options(-ffp-contract=off)
if(SWARMTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Lets the longest end-to-end reproductions skip themselves under the sanitizers
  # (they run in the Release build; every unit test runs in both).
  add_compile_definitions(SWARMTRACK_SANITIZED=1)
endif()

if(SWARMTRACK_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# One library; each module is a folder. CONFIGURE_DEPENDS picks up a new variant's file.
file(GLOB_RECURSE SWARMTRACK_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(swarmtrack_lib STATIC ${SWARMTRACK_SOURCES})
set_target_properties(swarmtrack_lib PROPERTIES OUTPUT_NAME swarmtrack)
add_library(swarmtrack::swarmtrack ALIAS swarmtrack_lib)
target_include_directories(swarmtrack_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(swarmtrack_lib
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE swarmtrack_warnings)
if(ompl_FOUND OR OMPL_FOUND)
  target_include_directories(swarmtrack_lib SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(swarmtrack_lib PRIVATE ${OMPL_LIBRARIES})
  target_compile_definitions(swarmtrack_lib PUBLIC SWARMTRACK_HAVE_OMPL=1)
endif()
# The experiment drivers (one per reproduction target, SPEC §7). Their own
# library with only experiments/ on the include path, so that an include of
# the CLI's headers from a driver fails to compile: the CLI depends on the
# experiments, never the reverse.
file(GLOB SWARMTRACK_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/experiments/*.cpp)
add_library(swarmtrack_experiments STATIC ${SWARMTRACK_EXPERIMENT_SOURCES})
target_include_directories(swarmtrack_experiments PUBLIC ${PROJECT_SOURCE_DIR}/experiments)
target_link_libraries(swarmtrack_experiments PUBLIC swarmtrack_lib CLI11::CLI11 PRIVATE swarmtrack_warnings)
# The drivers find scenarios/, python/ and docs/ in the source tree and run plots with this Python
# (public: their option structs default to paths under it).
target_compile_definitions(swarmtrack_experiments PUBLIC
  SWARMTRACK_PYTHON="${SWARMTRACK_PYTHON}"
  SWARMTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The CLI: one file per subcommand; `repro` builds its subcommands from the experiments' target list.
# The MPI backend of `sweep` is one file, built only with MPI.
file(GLOB SWARMTRACK_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*.cpp)
list(REMOVE_ITEM SWARMTRACK_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/sweep_mpi.cpp)
add_executable(swarmtrack ${SWARMTRACK_APP_SOURCES})
target_include_directories(swarmtrack PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(swarmtrack PRIVATE swarmtrack_experiments swarmtrack_lib CLI11::CLI11 swarmtrack_warnings)
if(SWARMTRACK_WITH_MPI AND MPI_CXX_FOUND)
  target_sources(swarmtrack PRIVATE ${PROJECT_SOURCE_DIR}/apps/sweep_mpi.cpp)
  target_link_libraries(swarmtrack PRIVATE MPI::MPI_CXX)
  target_compile_definitions(swarmtrack PRIVATE SWARMTRACK_HAVE_MPI=1)
  set(SWARMTRACK_HAVE_MPI ON)
else()
  set(SWARMTRACK_HAVE_MPI OFF)
endif()

# The Python package (python/, docs/python.md): swarmtrack._core into
# build/<tree>/python/swarmtrack/. Never in a sanitized tree (a sanitized
# extension fails in a plain interpreter). The library is then compiled as
# position-independent code for the module; -fno-semantic-interposition keeps
# the inlining of a non-PIC build.
option(SWARMTRACK_BUILD_PYTHON "Build the Python module swarmtrack._core (needs pybind11-dev)" ON)
if(SWARMTRACK_BUILD_PYTHON AND NOT SWARMTRACK_SANITIZE)
  set_target_properties(swarmtrack_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(swarmtrack_lib PRIVATE -fno-semantic-interposition)
  add_subdirectory(python)
  set(SWARMTRACK_HAVE_PYTHON ON)
else()
  set(SWARMTRACK_HAVE_PYTHON OFF)
endif()

if(SWARMTRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWARMTRACK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(SWARMTRACK_FUZZ)
  # Coverage and sanitizers on the input path only (the config screen, reader
  # and layering, the scenario's validation, the world built from a config;
  # the fuzz targets and the CLI's flag code in fuzz/): the engine's numerics
  # are not what these targets run, and instrumenting all of it makes this
  # tree too slow to build on a small machine.
  # The tree is configured at -O0 (make build-fuzz): the uninstrumented rest
  # compiles fastest so; the input path gets -O1 here.
  set(SWARMTRACK_FUZZ_FLAGS -O1 -gline-tables-only -fsanitize=fuzzer-no-link,address,undefined
      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  set_source_files_properties(src/core/archive.cpp src/core/layers.cpp src/core/safe_yaml.cpp
                              src/engine/scenario_config.cpp src/world/world.cpp
                              PROPERTIES COMPILE_OPTIONS "${SWARMTRACK_FUZZ_FLAGS}")
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(fuzz)
endif()

if(SWARMTRACK_TSAN)
  add_subdirectory(tsan)
endif()

# The vector-maths kernels only: fast-math is what makes glibc declare its SIMD log.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/vector_math.cpp ${PROJECT_SOURCE_DIR}/src/channel/gain_kernel.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS "-ffast-math;-ffp-contract=fast")

# Precompiled headers (docs/model.md §14): the standard and Eigen headers that
# nearly every file includes are parsed once per target, not once per file;
# the tests add GoogleTest, the drivers nlohmann-json, the CLI CLI11. The
# fast-math kernels above (other flags) compile without them. Not in the fuzz
# tree, whose input-path files have flags of their own.
option(SWARMTRACK_PCH "Precompile the headers most files include" ON)
if(SWARMTRACK_PCH AND NOT SWARMTRACK_FUZZ)
  set(SWARMTRACK_PCH_HEADERS <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <limits> <memory>
      <sstream> <string> <vector> <Eigen/Core>)
  target_precompile_headers(swarmtrack_lib PRIVATE ${SWARMTRACK_PCH_HEADERS})
  # With the standard headers from a PCH, GCC 12 reports warnings inside
  # libstdc++'s char_traits::copy (inlined std::string code, the family of the
  # -Wrestrict false positives above) in files that are clean without it:
  # -Wstringop-overflow in many, -Warray-bounds in the files below, which
  # compile without the PCH (a file that reports it joins this list).
  target_compile_options(swarmtrack_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overflow>)
  set(SWARMTRACK_PCH_SKIPPED src/core/archive.cpp src/engine/sweep.cpp experiments/fig6_9_solve.cpp
      experiments/process.cpp experiments/report.cpp)
  set(SWARMTRACK_PCH_SKIPPED_TESTS tests/e2e/sweep_backends_test.cpp tests/world/geojson_test.cpp)
  list(TRANSFORM SWARMTRACK_PCH_SKIPPED PREPEND ${PROJECT_SOURCE_DIR}/)
  list(TRANSFORM SWARMTRACK_PCH_SKIPPED_TESTS PREPEND ${PROJECT_SOURCE_DIR}/)
  set_source_files_properties(${SWARMTRACK_PCH_SKIPPED} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  target_precompile_headers(swarmtrack_experiments PRIVATE ${SWARMTRACK_PCH_HEADERS} <nlohmann/json.hpp>)
  target_precompile_headers(swarmtrack PRIVATE ${SWARMTRACK_PCH_HEADERS} <CLI/CLI.hpp>)
  if(SWARMTRACK_BUILD_TESTS)
    foreach(target ${SWARMTRACK_TEST_TARGETS})
      target_precompile_headers(${target} PRIVATE ${SWARMTRACK_PCH_HEADERS} <gtest/gtest.h>)
    endforeach()
    # Test sources' properties live in tests/' directory scope.
    set_source_files_properties(${SWARMTRACK_PCH_SKIPPED_TESTS} DIRECTORY ${PROJECT_SOURCE_DIR}/tests
                                PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
endif()

# The browser viewer of `swarmtrack view` (viewer/, docs/viewer.md): `npm ci`
# into the build tree (node_modules never sits in the source tree), then
# esbuild bundles three.js and the viewer into one script next to the CLI,
# which inlines it into every HTML page it writes.
if(SWARMTRACK_BUILD_VIEWER)
  find_program(SWARMTRACK_NPM npm)
  find_program(SWARMTRACK_NODE node)
  if(NOT SWARMTRACK_NPM OR NOT SWARMTRACK_NODE)
    message(FATAL_ERROR "swarmtrack: the browser viewer needs node and npm (scripts/install-deps.sh installs them); "
                        "configure with -DSWARMTRACK_BUILD_VIEWER=OFF to build without `swarmtrack view`")
  endif()
  set(SWARMTRACK_VIEWER_NPM_DIR ${CMAKE_BINARY_DIR}/viewer-npm)
  set(SWARMTRACK_VIEWER_MODULES ${SWARMTRACK_VIEWER_NPM_DIR}/node_modules)
  set(SWARMTRACK_VIEWER_BUNDLE ${CMAKE_BINARY_DIR}/swarmtrack-viewer.js)
  file(MAKE_DIRECTORY ${SWARMTRACK_VIEWER_NPM_DIR})
  add_custom_command(OUTPUT ${SWARMTRACK_VIEWER_MODULES}/.swarmtrack-stamp
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/viewer/package.json
            ${PROJECT_SOURCE_DIR}/viewer/package-lock.json ${SWARMTRACK_VIEWER_NPM_DIR}/
    COMMAND ${SWARMTRACK_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${SWARMTRACK_VIEWER_MODULES}/.swarmtrack-stamp
    WORKING_DIRECTORY ${SWARMTRACK_VIEWER_NPM_DIR}
    DEPENDS ${PROJECT_SOURCE_DIR}/viewer/package.json ${PROJECT_SOURCE_DIR}/viewer/package-lock.json
    COMMENT "viewer: npm ci (three, esbuild, playwright-core) into the build tree")
  file(GLOB SWARMTRACK_VIEWER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/src/*.js)
  # NODE_PATH lets esbuild resolve `three` from the build tree's node_modules.
  add_custom_command(OUTPUT ${SWARMTRACK_VIEWER_BUNDLE}
    COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${SWARMTRACK_VIEWER_MODULES}
            ${SWARMTRACK_VIEWER_MODULES}/.bin/esbuild ${PROJECT_SOURCE_DIR}/viewer/src/main.js
            --bundle --minify --format=iife --target=es2020 --legal-comments=none --log-level=warning
            --outfile=${SWARMTRACK_VIEWER_BUNDLE}
    DEPENDS ${SWARMTRACK_VIEWER_MODULES}/.swarmtrack-stamp ${SWARMTRACK_VIEWER_SOURCES}
    COMMENT "viewer: esbuild bundle -> swarmtrack-viewer.js")
  add_custom_target(swarmtrack_viewer ALL DEPENDS ${SWARMTRACK_VIEWER_BUNDLE})
  add_dependencies(swarmtrack swarmtrack_viewer)
endif()
