# The job service: store, workers and HTTP layer with a fake solver (fast), then the real
# `slopesph serve` over HTTP on loopback (see service_e2e_test.py).
add_library(slopesph_service_fakes STATIC fake_contract.cc)
target_include_directories(slopesph_service_fakes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_service_fakes PUBLIC slopesph_service_store slopesph_api
                      PRIVATE slopesph_warnings)

slopesph_add_gtest(service_store service job_store_test.cc byte_range_auth_test.cc
                   LIBS slopesph_service_store SQLite::SQLite3)
slopesph_add_gtest(service_workers service worker_pool_test.cc LIBS slopesph_service_fakes)
