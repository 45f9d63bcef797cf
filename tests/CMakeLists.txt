# Test layers by ctest label: unit, verification, regression, service.
find_package(GTest REQUIRED)
include(GoogleTest)

# Python clients used by tests: the first python3 that imports Debian's h5py and jsonschema.
execute_process(COMMAND bash -c "for p in $(which -a python3) /usr/bin/python3; do $p -c 'import h5py, jsonschema, yaml' 2>/dev/null && echo $p && break; done"
                OUTPUT_VARIABLE SLOPESPH_PYTHON OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT SLOPESPH_PYTHON)
  message(FATAL_ERROR "no python3 with h5py, jsonschema and yaml: run deploy/install-deps.sh")
endif()

# slopesph_add_gtest(NAME LABEL SOURCES... [LIBS libs...])
function(slopesph_add_gtest name label)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main slopesph_warnings)
  # Passive OpenMP waits: ctest -j runs tests side by side on few cores, where spinning threads
  # would steal the cores the other test's threads need.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
                       DISCOVERY_TIMEOUT 60)
endfunction()

foreach(layer unit verification regression api results service bench stability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
