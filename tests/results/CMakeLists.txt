# Result files (HDF5 + XDMF + summary.json) and `slopesph run`: the writer fed a synthetic run
# (unit), run_job driving the solver on a tiny slope, and the command line as a user meets it
# (regression).
add_library(slopesph_results_testing STATIC synthetic_run.cc h5_reader.cc)
target_include_directories(slopesph_results_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_results_testing PUBLIC slopesph_results PRIVATE slopesph_warnings)

slopesph_add_gtest(results_writer_test unit result_writer_test.cc
                   LIBS slopesph_results_testing nlohmann_json::nlohmann_json)
slopesph_add_gtest(results_progress_meter_test unit progress_meter_test.cc LIBS slopesph_results)
slopesph_add_gtest(results_strength_reduction_comparison unit strength_reduction_comparison_test.cc
                   LIBS slopesph_results slopesph_stability)
slopesph_add_gtest(results_report_text unit report_text_test.cc LIBS slopesph_plots)
slopesph_add_gtest(results_sweep_columns unit sweep_columns_test.cc
                   LIBS slopesph_results slopesph_sweep_table)
slopesph_add_gtest(results_run_job_test regression run_job_test.cc
                   LIBS slopesph_results_testing nlohmann_json::nlohmann_json)

add_executable(write_synthetic_result write_synthetic_result.cc)
target_link_libraries(write_synthetic_result PRIVATE slopesph_results_testing slopesph_plots
                                                     nlohmann_json::nlohmann_json slopesph_warnings)

set(tiny_scenario ${CMAKE_CURRENT_SOURCE_DIR}/tiny-slope.json)
set(check_files ${CMAKE_CURRENT_SOURCE_DIR}/check_result_files.py)

# The result files read back with h5py and xml.etree, as a user would.
add_test(NAME results_synthetic_files_read_by_python
         COMMAND ${SLOPESPH_PYTHON} ${check_files} ${CMAKE_CURRENT_BINARY_DIR}/synthetic
                 -- $<TARGET_FILE:write_synthetic_result> ${CMAKE_CURRENT_BINARY_DIR}/synthetic)
set_tests_properties(results_synthetic_files_read_by_python PROPERTIES LABELS unit)
add_test(NAME results_slopesph_run_read_by_python
         COMMAND ${SLOPESPH_PYTHON} ${check_files} ${CMAKE_CURRENT_BINARY_DIR}/tiny --solver-run
                 -- $<TARGET_FILE:slopesph> run ${tiny_scenario}
                    --out ${CMAKE_CURRENT_BINARY_DIR}/tiny --threads 1)
set_tests_properties(results_slopesph_run_read_by_python PROPERTIES LABELS regression)

# Bad files, bad arguments and Ctrl-C: one line, the documented exit code, no result files.
add_test(NAME results_slopesph_run_failures
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_run_command.py
                 $<TARGET_FILE:slopesph> ${tiny_scenario} ${CMAKE_CURRENT_BINARY_DIR}/failures)
set_tests_properties(results_slopesph_run_failures PROPERTIES LABELS regression)

# ParaView's own XDMF readers (the legacy one and both Xdmf3 ones) on a real run. ParaView is not
# a build dependency: without pvbatch the test is not registered.
find_program(SLOPESPH_PVBATCH pvbatch)
if(SLOPESPH_PVBATCH)
  add_test(NAME results_paraview_opens_xdmf
           COMMAND ${SLOPESPH_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/check_paraview_opens.py
                   ${CMAKE_CURRENT_BINARY_DIR}/paraview -- $<TARGET_FILE:slopesph> run
                   ${tiny_scenario} --out ${CMAKE_CURRENT_BINARY_DIR}/paraview --threads 1)
  set_tests_properties(results_paraview_opens_xdmf PROPERTIES LABELS regression)
else()
  message(STATUS "pvbatch not found: results_paraview_opens_xdmf not registered")
endif()

# Killed twice (SIGKILL, then SIGTERM) and resumed: bitwise the uninterrupted run.
add_test(NAME results_slopesph_run_resumed
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_resume.py
                 $<TARGET_FILE:slopesph> ${PROJECT_SOURCE_DIR}/tests/service/scenarios/tiny-2m.json
                 ${CMAKE_CURRENT_BINARY_DIR}/resumed)
set_tests_properties(results_slopesph_run_resumed PROPERTIES LABELS regression TIMEOUT 300)

# `slopesph sweep`: members to subfolders, summary.csv beside them, interrupted and finished.
add_test(NAME results_slopesph_sweep
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_command.py
                 $<TARGET_FILE:slopesph> ${PROJECT_SOURCE_DIR}/tests/service/scenarios/tiny-2m.json
                 ${CMAKE_CURRENT_BINARY_DIR}/sweep)
set_tests_properties(results_slopesph_sweep PROPERTIES LABELS regression TIMEOUT 300)

# The pictures: written by `slopesph run`, drawn again by `slopesph plot`, the critical circle
# when present, bad input refused.
add_test(NAME results_slopesph_pictures
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_pictures.py
                 $<TARGET_FILE:slopesph> ${tiny_scenario} ${CMAKE_CURRENT_BINARY_DIR}/pictures)
set_tests_properties(results_slopesph_pictures PROPERTIES LABELS regression TIMEOUT 120)

# report.pdf: pages, size and pixels through poppler-utils (pdfinfo, pdftoppm, pdftotext), the
# summary's answers in its text, `slopesph report` drawing it again.
add_test(NAME results_slopesph_report
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
                 $<TARGET_FILE:slopesph> ${tiny_scenario} ${CMAKE_CURRENT_BINARY_DIR}/report)
set_tests_properties(results_slopesph_report PROPERTIES LABELS regression TIMEOUT 120)
