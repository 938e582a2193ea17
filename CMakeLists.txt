# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(elfric VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Elastic friction laws in closed form: normal laws, tangential laws with memory")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ELFRIC_BUILD_TESTS "Build the test suite" ON)
option(ELFRIC_BUILD_CLI "Build the elfric command-line tool" ON)
option(ELFRIC_BUILD_EXAMPLES "Build the documentation examples (docs/examples)" ON)
# elfric-bench is built by default when Google Benchmark (Debian libbenchmark-dev) is found.
find_package(benchmark QUIET)
option(ELFRIC_BUILD_BENCH "Build elfric-bench (needs Google Benchmark)" ${benchmark_FOUND})
option(ELFRIC_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ELFRIC_BUILD_CAPI "Build libelfric_c (the C API, capi/elfric.h)" ON)
option(ELFRIC_BUILD_PYTHON "Build the Python module elfric (needs pybind11 and numpy; not with ELFRIC_SANITIZE)" ON)
option(ELFRIC_CHECKED "Check engine invariants at every step (debug aid)" OFF)
# elfric-lammps (lammps/) is built when Debian's LAMMPS is found, in builds without sanitizers
# (liblammps is not instrumented). scripts/setup_lammps.sh installs it.
find_package(LAMMPS QUIET)
if(LAMMPS_FOUND AND NOT ELFRIC_SANITIZE)
  set(ELFRIC_LAMMPS_DEFAULT ON)
else()
  set(ELFRIC_LAMMPS_DEFAULT OFF)
endif()
option(ELFRIC_BUILD_LAMMPS "Build elfric-lammps (needs Debian's liblammps-dev)" ${ELFRIC_LAMMPS_DEFAULT})

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)

set(ELFRIC_WARNINGS -Wall -Wextra -Wpedantic)
if(ELFRIC_SANITIZE)
  # -O1 (placed after the build type's -O3, so it wins): the optimisation AddressSanitizer's
  # documentation recommends; it halves the instrumented build's compile time against -O3.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Sources include each other as <elfric/laws/...>: the build tree sees the
# source root under that name, and the install puts headers in include/elfric.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include)
file(CREATE_LINK ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include/elfric SYMBOLIC)

file(GLOB_RECURSE ELFRIC_HEADERS CONFIGURE_DEPENDS
     RELATIVE ${PROJECT_SOURCE_DIR}
     laws/*.hpp history/*.hpp models/*.hpp tables/*.hpp)
list(APPEND ELFRIC_HEADERS elfric.hpp)

add_library(elfric
  models/material.cpp
  models/law_registry.cpp
  models/parse.cpp
  models/sphere_scene.cpp
  models/chung_ooi.cpp
  models/table_file.cpp
  laws/tabulated.cpp
  history/traction_increment.cpp
  models/path_file.cpp
  tables/atomic_file.cpp
  tables/table_format.cpp
  tables/verify.cpp)
add_library(elfric::elfric ALIAS elfric)
target_sources(elfric PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${ELFRIC_HEADERS})
target_include_directories(elfric PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(elfric PUBLIC cxx_std_20)
target_link_libraries(elfric PUBLIC Boost::headers GSL::gsl fmt::fmt)
target_compile_options(elfric PRIVATE ${ELFRIC_WARNINGS})
if(ELFRIC_CHECKED)
  target_compile_definitions(elfric PUBLIC ELFRIC_CHECKED=1)
endif()
set_target_properties(elfric PROPERTIES EXPORT_NAME elfric POSITION_INDEPENDENT_CODE ON)

if(ELFRIC_BUILD_CLI)
  add_subdirectory(cli)
endif()
# The Python module: Debian's interpreter (it has numpy and pytest), never under the sanitizers
# (an instrumented extension in an uninstrumented python3 needs LD_PRELOAD).
if(ELFRIC_BUILD_PYTHON AND NOT ELFRIC_SANITIZE)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 CONFIG)
  if(Python_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "elfric Python module skipped: needs python3-dev, python3-numpy, pybind11-dev")
  endif()
endif()
if(ELFRIC_BUILD_CAPI)
  enable_language(C)
  add_subdirectory(capi)
endif()

install(TARGETS elfric EXPORT elfricTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/elfric)
install(EXPORT elfricTargets NAMESPACE elfric:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/elfric)
configure_package_config_file(cmake/elfricConfig.cmake.in
  ${PROJECT_BINARY_DIR}/elfricConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/elfric)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/elfricConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/elfricConfig.cmake ${PROJECT_BINARY_DIR}/elfricConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/elfric)

# lammps/: the elfric side of the coupling always (tested in every build), elfric-lammps when enabled.
add_subdirectory(lammps)

if(ELFRIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ELFRIC_BUILD_EXAMPLES)
  add_subdirectory(docs/examples)
endif()
if(ELFRIC_BUILD_BENCH AND NOT benchmark_FOUND)
  message(STATUS "elfric-bench skipped: Google Benchmark not found (apt install libbenchmark-dev)")
elseif(ELFRIC_BUILD_BENCH)
  find_package(Threads REQUIRED)
  add_subdirectory(bench)
endif()
