find_package(Catch2 REQUIRED)
include(Catch)
add_executable(elfric_tests
  test_laws_contract.cpp
  test_laws_spot.cpp
  test_materials.cpp)
target_link_libraries(elfric_tests PRIVATE elfric::elfric Catch2::Catch2WithMain)
target_compile_options(elfric_tests PRIVATE ${ELFRIC_WARNINGS})
catch_discover_tests(elfric_tests)
