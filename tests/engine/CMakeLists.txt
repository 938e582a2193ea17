# SPDX-License-Identifier: MIT
# Issue 11: the engine at exact coincidences, long ±Q cycling, the exception fuzz, the error bound.
add_executable(elfric_engine_tests test_coincidence.cpp test_cycling.cpp test_fuzz.cpp test_engine_items.cpp test_error_bound.cpp
                   test_merge_policy.cpp)
target_link_libraries(elfric_engine_tests PRIVATE elfric::elfric Catch2::Catch2WithMain)
target_compile_options(elfric_engine_tests PRIVATE ${ELFRIC_WARNINGS})
# Cases tagged [long] (the 10⁵-cycle runs) carry the ctest label `long`, which the sanitizer
# pass of scripts/test.sh leaves out (`ctest -LE long`): under ASan they would cost minutes.
# Every case is named engine.<case> (ctest -R engine).
catch_discover_tests(elfric_engine_tests TEST_SPEC "~[long]" TEST_PREFIX "engine." TEST_LIST elfric_engine_tests_short)
catch_discover_tests(elfric_engine_tests TEST_SPEC "[long]" TEST_PREFIX "engine." TEST_LIST elfric_engine_tests_long
                     PROPERTIES LABELS long)

# The same engine with its invariant checks compiled in (issue 18, item 19).
add_executable(elfric_engine_checked_tests test_checked_items.cpp test_fuzz.cpp)
target_link_libraries(elfric_engine_checked_tests PRIVATE elfric::elfric Catch2::Catch2WithMain)
target_compile_options(elfric_engine_checked_tests PRIVATE ${ELFRIC_WARNINGS})
target_compile_definitions(elfric_engine_checked_tests PRIVATE ELFRIC_CHECKED=1)
catch_discover_tests(elfric_engine_checked_tests TEST_PREFIX "engine.")
