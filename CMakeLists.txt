cmake_minimum_required(VERSION 3.18)
project(vppsim VERSION 0.1 LANGUAGES CXX)

# Planar legged locomotion (TSLIP / XTSLIP) on Simbody. One library per
# folder, in layers (docs/architecture.md): each links only the one below it,
# so an upward call fails to link, and tools/check_layers.sh (a test) refuses
# an upward include. Their objects make the shared libvppsim, which the
# vppsim executable and plugin laws link (app/CMakeLists.txt); its SDK,
# CMake package and scenarios are installed by `cmake --install`, and
# `cpack -G DEB` packs the same files.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# The layers' objects go into the shared library too, so they are compiled
# position-independent, and with hidden visibility: libvppsim exports only
# what VPPSIM_API marks (bodies/export.h), the SDK of docs/plugins.md.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
# The soname's number: raised with every release that breaks the SDK's
# binary interface (docs/plugins.md, "What the SDK keeps stable").
set(VPPSIM_SOVERSION 0)
include(GNUInstallDirs)

# Debian's libSimTK is built without NDEBUG; inline StateImpl code compiled
# with NDEBUG disagrees with the library and crashes (docs/architecture.md,
# Simbody pitfalls).
foreach(flags CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO CMAKE_CXX_FLAGS_MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" ${flags} "${${flags}}")
endforeach()

find_package(Simbody REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Distributed sweeps over MPI (study/sweep_mpi.h) when an MPI C library is
# found; FindMPI's C component needs the C language. Without it vppsim
# builds and sweeps on one machine.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI COMPONENTS C)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

function(vppsim_layer name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

add_subdirectory(bodies)
add_subdirectory(controllers)
add_subdirectory(forces)
add_subdirectory(events)
add_subdirectory(sim)
add_subdirectory(analysis)
add_subdirectory(scenario)
add_subdirectory(study)
add_subdirectory(output)
add_subdirectory(app)

# The Python module (python/, docs/python.md), for Debian's /usr/bin/python3
# with pybind11-dev: built when both are found, unless turned off; before
# the install rules, whose .deb recommends what it needs.
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built and tested for")
find_package(pybind11 CONFIG QUIET)
option(VPPSIM_BUILD_PYTHON "Build the Python module vppsim (python/)" ${pybind11_FOUND})
if(VPPSIM_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "VPPSIM_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev python3-dev)")
  endif()
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

option(VPPSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
if(VPPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# A libFuzzer target of the scenario reader, clang only: tools/fuzz.sh.
option(VPPSIM_FUZZ "Build the libFuzzer target of the scenario reader (clang)" OFF)
if(VPPSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Google Benchmark (bench/), when found; the sanitizer build leaves it out.
option(VPPSIM_BUILD_BENCH "Build bench/ if Google Benchmark is found" ON)
if(VPPSIM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
