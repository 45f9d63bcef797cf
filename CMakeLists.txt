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

# The git commit, recorded in results and benchmarks.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SLOPESPH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SLOPESPH_GIT_COMMIT)
  set(SLOPESPH_GIT_COMMIT "unknown")
endif()
# Re-configure after each commit or checkout (git appends to logs/HEAD), so the recorded commit
# does not go stale in an existing build folder.
execute_process(COMMAND git rev-parse --absolute-git-dir WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SLOPESPH_GIT_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(SLOPESPH_GIT_DIR AND EXISTS ${SLOPESPH_GIT_DIR}/logs/HEAD)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SLOPESPH_GIT_DIR}/logs/HEAD)
endif()

add_subdirectory(solver)
add_subdirectory(api)
add_subdirectory(server)

if(SLOPESPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
