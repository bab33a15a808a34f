# swarmtrack._core, the compiled half of the Python package (docs/python.md).
# The package is assembled in ${CMAKE_BINARY_DIR}/python/swarmtrack: the
# module, and a symbolic link to each file and folder of python/swarmtrack.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${SWARMTRACK_PYTHON})
find_package(pybind11 2.10 CONFIG REQUIRED)

set(SWARMTRACK_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/swarmtrack)
file(GLOB SWARMTRACK_PYTHON_FILES CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/swarmtrack/*)
file(MAKE_DIRECTORY ${SWARMTRACK_PYTHON_PACKAGE})
foreach(entry ${SWARMTRACK_PYTHON_FILES})
  get_filename_component(name ${entry} NAME)
  if(NOT name STREQUAL "__pycache__")
    file(CREATE_LINK ${entry} ${SWARMTRACK_PYTHON_PACKAGE}/${name} SYMBOLIC)
  endif()
endforeach()

file(GLOB SWARMTRACK_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
# The CLI's command tree for swarmtrack.cli() (bindings/cli.cpp): apps/ as the
# fuzz target takes it, without main(), MPI and `repro` (the experiment drivers).
file(GLOB SWARMTRACK_PYTHON_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*.cpp)
list(REMOVE_ITEM SWARMTRACK_PYTHON_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/main.cpp
     ${PROJECT_SOURCE_DIR}/apps/sweep_mpi.cpp ${PROJECT_SOURCE_DIR}/apps/command_repro.cpp)
pybind11_add_module(swarmtrack_python MODULE NO_EXTRAS ${SWARMTRACK_BINDING_SOURCES} ${SWARMTRACK_PYTHON_APP_SOURCES})
target_include_directories(swarmtrack_python PRIVATE ${PROJECT_SOURCE_DIR}/apps)
set_target_properties(swarmtrack_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SWARMTRACK_PYTHON_PACKAGE}
  CXX_VISIBILITY_PRESET hidden)
target_link_libraries(swarmtrack_python PRIVATE swarmtrack_lib CLI11::CLI11 swarmtrack_warnings)
# `swarmtrack` (the CLI) builds the module too, so that `make` and the tests have it.
add_dependencies(swarmtrack swarmtrack_python)
