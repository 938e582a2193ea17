# SPDX-License-Identifier: MIT
# elfric-bench: Google Benchmark (Debian libbenchmark-dev) timing of the history engine against DEM practice (issue 7).
add_executable(elfric_bench main.cpp)
set_target_properties(elfric_bench PROPERTIES OUTPUT_NAME elfric-bench)
target_link_libraries(elfric_bench PRIVATE elfric::elfric benchmark::benchmark Threads::Threads)
target_compile_options(elfric_bench PRIVATE ${ELFRIC_WARNINGS})

# Smoke run (< 5 s): every method of issue 7 must be in the JSON with finite numbers. Not a timing assertion.
if(ELFRIC_BUILD_TESTS)
  add_test(NAME elfric_bench_smoke
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:elfric_bench> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_smoke.cmake)
  set_tests_properties(elfric_bench_smoke PROPERTIES TIMEOUT 60 LABELS bench)
  add_test(NAME bench.refuses
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:elfric_bench> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/refuses.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_refusals.cmake)
  set_tests_properties(bench.refuses PROPERTIES TIMEOUT 60 LABELS bench)
  # The --profile targets (callgrind's loop), scalar and vector: each runs, an unknown name is refused.
  add_test(NAME bench.profile COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:elfric_bench>
                                      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_profile.cmake)
  set_tests_properties(bench.profile PROPERTIES TIMEOUT 120 LABELS bench)
endif()

# The C API's overhead against the C++ step (issue 13): docs/c_api.md quotes its ratios.
if(TARGET elfric_c)
  add_executable(elfric_capi_overhead capi_overhead.cpp)
  set_target_properties(elfric_capi_overhead PROPERTIES OUTPUT_NAME elfric-capi-overhead)
  target_link_libraries(elfric_capi_overhead PRIVATE elfric::c elfric::elfric)
  target_compile_options(elfric_capi_overhead PRIVATE ${ELFRIC_WARNINGS})
endif()
