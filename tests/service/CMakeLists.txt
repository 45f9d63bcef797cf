# The job service: store, workers and HTTP layer with a fake solver (fast), then the real
# `slopesph serve` over HTTP on loopback (see service_e2e_test.py).
add_library(slopesph_service_fakes STATIC fake_contract.cc)
target_include_directories(slopesph_service_fakes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_service_fakes PUBLIC slopesph_service_store slopesph_api
                      PRIVATE slopesph_warnings)

slopesph_add_gtest(service_store service job_store_test.cc job_store_slurm_test.cc
                   byte_range_auth_test.cc result_store_test.cc LIBS slopesph_service_store SQLite::SQLite3)
slopesph_add_gtest(service_workers service worker_pool_test.cc LIBS slopesph_service_fakes)

add_executable(fake_serve fake_serve_main.cc)
target_link_libraries(fake_serve PRIVATE slopesph_service_fakes slopesph_service_http slopesph_warnings)
slopesph_add_gtest(service_callbacks service callbacks_test.cc LIBS slopesph_service_http)
slopesph_add_gtest(service_slurm_outcome unit slurm_outcome_test.cc LIBS slopesph_service_http)
slopesph_add_gtest(service_openapi service openapi_routes_test.cc readiness_test.cc
                   status_document_test.cc connection_stream_test.cc
                   LIBS slopesph_service_fakes slopesph_service_http)

# HTTP on loopback against fake_serve: the serving code of `slopesph serve` with a stand-in solver.
foreach(script ogc_documents_test http_behaviour_test hostile_input_test connection_test
               store_faults_test sweeps_test callbacks_test)
  add_test(NAME service_fake_${script}
           COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}.py $<TARGET_FILE:fake_serve>)
  set_tests_properties(service_fake_${script} PROPERTIES LABELS service TIMEOUT 180)
endforeach()

# The same over `slopesph serve` with the real solver, once api/ and results/ are built (see
# server/service/CMakeLists.txt). Tiny 2 m scenarios in scenarios/ keep these to seconds each.
if(EXISTS ${PROJECT_SOURCE_DIR}/api/scenario_json.cc AND EXISTS ${PROJECT_SOURCE_DIR}/server/results/run_job.cc)
  foreach(script solver_service_test ogc_documents_solver_test curl_walkthrough_test
                 resume_service_test sweep_walkthrough_test limit_equilibrium_service_test)
    add_test(NAME service_${script}
             COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}.py $<TARGET_FILE:slopesph> serve)
    set_tests_properties(service_${script} PROPERTIES LABELS service TIMEOUT 300)
  endforeach()
  # One set of executor behaviour tests, against the local workers and against a throwaway
  # slurmctld + slurmd (slurm_cluster.py); the Slurm ones are skipped where Slurm is not installed
  # (deploy/install-deps.sh installs it). slurm_executor_test.py: what only the Slurm executor does.
  foreach(executor local slurm)
    add_test(NAME service_executor_${executor}_test
             COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/executor_behaviour_test.py
                     $<TARGET_FILE:slopesph> ${executor})
    set_tests_properties(service_executor_${executor}_test PROPERTIES LABELS service TIMEOUT 300
                         SKIP_RETURN_CODE 77)
  endforeach()
  set_tests_properties(service_executor_slurm_test PROPERTIES RUN_SERIAL TRUE)
  add_test(NAME service_slurm_executor_test
           COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/slurm_executor_test.py
                   $<TARGET_FILE:slopesph>)
  set_tests_properties(service_slurm_executor_test PROPERTIES LABELS service TIMEOUT 300
                       SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
