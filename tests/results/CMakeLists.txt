# Result files: the HDF5 writer, XDMF and summary.json, tested without the solver.
add_library(slopesph_results_testing STATIC synthetic_run.cc h5_reader.cc)
target_include_directories(slopesph_results_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_results_testing PUBLIC slopesph_results PRIVATE slopesph_warnings)

slopesph_add_gtest(results_writer_test unit result_writer_test.cc
                   LIBS slopesph_results_testing)

add_executable(write_synthetic_result write_synthetic_result.cc)
target_link_libraries(write_synthetic_result PRIVATE slopesph_results_testing slopesph_warnings)

# The synthetic result read back with h5py and xml.etree, as a user would.
add_test(NAME results_files_read_by_python
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_result_files.py
                 ${CMAKE_CURRENT_BINARY_DIR}/synthetic -- $<TARGET_FILE:write_synthetic_result>
                 ${CMAKE_CURRENT_BINARY_DIR}/synthetic)
set_tests_properties(results_files_read_by_python PROPERTIES LABELS unit)
