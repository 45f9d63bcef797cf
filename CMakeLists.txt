cmake_minimum_required(VERSION 3.25)
project(SlopeSPH VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SLOPESPH_WERROR "Treat compiler warnings as errors" OFF)
option(SLOPESPH_BUILD_TESTS "Build the test suite" ON)

# Warnings for the project's own targets only.
add_library(slopesph_warnings INTERFACE)
target_compile_options(slopesph_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                   -Wno-sign-conversion)
if(SLOPESPH_WERROR)
  target_compile_options(slopesph_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# Command lines (libcli11-dev, header-only). Its CMake config defines CLI11::CLI11; without one
# (the header copied in by hand) the header's include path is enough.
find_package(CLI11 2 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# The git commit, recorded in results and benchmarks: a header rewritten at every build when the
# commit (or whether the tracked files differ from it) changed, included by the two users.
set(SLOPESPH_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(slopesph_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUT=${SLOPESPH_GENERATED_DIR}/slopesph_version.h
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${SLOPESPH_GENERATED_DIR}/slopesph_version.h
  VERBATIM)

add_subdirectory(solver)
add_subdirectory(newmark)  # Newmark (1965) sliding block beside the SPH result
add_subdirectory(stability)  # limit equilibrium
add_subdirectory(api)
add_subdirectory(server)

if(SLOPESPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
