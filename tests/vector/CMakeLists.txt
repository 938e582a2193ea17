# SPDX-License-Identifier: MIT
add_executable(elfric_vector_tests test_radial_reference.cpp test_vector_spring.cpp test_square_cells.cpp test_vector_bed.cpp
                                   test_vector_engine.cpp test_vector_frame.cpp test_vec2.cpp test_node_bed.cpp)
target_link_libraries(elfric_vector_tests PRIVATE elfric::elfric Catch2::Catch2WithMain)
target_compile_options(elfric_vector_tests PRIVATE ${ELFRIC_WARNINGS})
catch_discover_tests(elfric_vector_tests)

# The table of docs/vector.md: every model against the radial reference on the named paths.
add_executable(elfric_vector_table vector_table.cpp)
target_link_libraries(elfric_vector_table PRIVATE elfric::elfric)
target_include_directories(elfric_vector_table PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # the 3D shortcut, shared with elfric-bench
target_compile_options(elfric_vector_table PRIVATE ${ELFRIC_WARNINGS})

# The engine's hot path does not allocate (counting operator new: its own executable; not with
# AddressSanitizer, whose operator new a replacement clashes with).
if(NOT ELFRIC_SANITIZE)
  add_executable(elfric_vector_alloc_tests test_vector_alloc.cpp)
  target_link_libraries(elfric_vector_alloc_tests PRIVATE elfric::elfric Catch2::Catch2WithMain)
  target_compile_options(elfric_vector_alloc_tests PRIVATE ${ELFRIC_WARNINGS})
  catch_discover_tests(elfric_vector_alloc_tests)
endif()
