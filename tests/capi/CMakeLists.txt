# SPDX-License-Identifier: MIT
# The C API (issue 13): Catch2 against the C++ library; the C and Fortran examples against the C++ scene.
add_executable(elfric_capi_tests test_capi.cpp test_capi_merge.cpp test_capi_vector.cpp)
target_link_libraries(elfric_capi_tests PRIVATE elfric::c elfric::elfric Catch2::Catch2WithMain)
find_package(Threads REQUIRED)
target_link_libraries(elfric_capi_tests PRIVATE Threads::Threads)
target_compile_options(elfric_capi_tests PRIVATE ${ELFRIC_WARNINGS})
catch_discover_tests(elfric_capi_tests)

# The reference: the default scene's fretting rows from the C++ library.
add_executable(elfric_scene_fretting scene_fretting.cpp)
target_link_libraries(elfric_scene_fretting PRIVATE elfric::elfric)

# examples/c, compiled as C99 with warnings as a user would.
add_executable(elfric_example_c ${PROJECT_SOURCE_DIR}/examples/c/mindlin.c)
set_target_properties(elfric_example_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(elfric_example_c PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(elfric_example_c PRIVATE elfric::c m)
add_test(NAME capi.example_c
         COMMAND ${CMAKE_COMMAND} -DEXAMPLE=$<TARGET_FILE:elfric_example_c>
                 -DREFERENCE=$<TARGET_FILE:elfric_scene_fretting> -DTOLERANCE=1e-15
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_c -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.cmake)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/example_c)

# examples/c as a separate project against an install of this build tree (find_package(elfric), elfric::c).
add_test(NAME capi.c_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/c_consumer -DBUILD_TYPE=$<CONFIG>
                 -DEXAMPLE=c -DPROGRAM=mindlin -DLANG=C -DCOMPILER=${CMAKE_C_COMPILER}
                 "-DSANITIZE_FLAGS=${consumer_flags}" -P ${PROJECT_SOURCE_DIR}/tests/consumer_test.cmake)
set_tests_properties(capi.c_consumer PROPERTIES TIMEOUT 300)

# examples/fortran through iso_c_binding (gfortran); linked by gfortran, with the sanitizer flags of the build.
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  # A Fortran 2008 program: the bindings module and `source`, warnings as errors, linked by gfortran.
  function(elfric_fortran_program target source)
    string(REPLACE "elfric_" "" work ${target})
    add_executable(${target} ${PROJECT_SOURCE_DIR}/examples/fortran/elfric_binding.f90 ${source})
    set_target_properties(${target} PROPERTIES Fortran_STANDARD 2008 LINKER_LANGUAGE Fortran
                          Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${work}_modules)
    target_compile_options(${target} PRIVATE -std=f2008 -Wall -Werror)
    target_link_libraries(${target} PRIVATE elfric::c)
  endfunction()
  # One example: examples/fortran/<program>; ctest <test> compares its numbers with <reference>'s.
  function(elfric_fortran_example target program test reference tolerance)
    string(REPLACE "elfric_" "" work ${target})
    elfric_fortran_program(${target} ${PROJECT_SOURCE_DIR}/examples/fortran/${program})
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${work})
    add_test(NAME ${test}
             COMMAND ${CMAKE_COMMAND} -DEXAMPLE=$<TARGET_FILE:${target}> -DREFERENCE=$<TARGET_FILE:${reference}>
                     -DTOLERANCE=${tolerance} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${work}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.cmake)
  endfunction()
  elfric_fortran_example(elfric_example_fortran mindlin.f90 capi.example_fortran elfric_scene_fretting 1e-15)
  # The two-component form: a circular orbit, twist, tilt and batch, against the C++ vector engine, to the bit.
  add_executable(elfric_vector_orbit vector_orbit.cpp)
  target_link_libraries(elfric_vector_orbit PRIVATE elfric::elfric)
  target_compile_options(elfric_vector_orbit PRIVATE ${ELFRIC_WARNINGS})
  elfric_fortran_example(elfric_example_fortran_orbit orbit.f90 capi.example_fortran_orbit elfric_vector_orbit 0)
  # The bindings' elfric_engine_options against the C struct (size, defaults, full_stack_merge's offset).
  elfric_fortran_program(elfric_fortran_options ${CMAKE_CURRENT_SOURCE_DIR}/fortran_options.f90)
  add_test(NAME capi.fortran_options COMMAND elfric_fortran_options)
else()
  message(STATUS "examples/fortran skipped: no Fortran compiler (apt install gfortran)")
endif()

# The Python module: pytest and the examples (Release build only: see the top-level CMakeLists).
if(TARGET elfric_python)
  set(python_env "PYTHONPATH=${ELFRIC_PYTHON_DIR}" "MPLBACKEND=Agg" "ELFRIC_SCENE_FRETTING=$<TARGET_FILE:elfric_scene_fretting>")
  if(TARGET elfric_cli)
    list(APPEND python_env "ELFRIC_CLI=$<TARGET_FILE:elfric_cli>")
  endif()
  add_test(NAME python.pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/example_python)
  add_test(NAME python.example_fretting
           COMMAND ${CMAKE_COMMAND} "-DEXAMPLE=${Python_EXECUTABLE};${PROJECT_SOURCE_DIR}/examples/python/fretting.py;${CMAKE_CURRENT_BINARY_DIR}/example_python/fretting.png"
                   -DREFERENCE=$<TARGET_FILE:elfric_scene_fretting> -DTOLERANCE=1e-15
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_python -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.cmake)
  add_test(NAME python.example_rounded_punch
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/rounded_punch_traction.py
                   ${CMAKE_CURRENT_BINARY_DIR}/example_python/rounded_punch.png)
  set_tests_properties(python.pytest python.example_fretting python.example_rounded_punch PROPERTIES ENVIRONMENT "${python_env}")
endif()
