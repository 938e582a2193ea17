# SPDX-License-Identifier: MIT
# Installs elfric from BUILD_DIR into a fresh prefix, then configures, builds and runs one of the
# examples against it (find_package(elfric)), as a user of the installed package would.
# -D: SOURCE_DIR, BUILD_DIR, WORK_DIR, BUILD_TYPE, EXAMPLE (folder under examples/), PROGRAM (the
#     executable it builds), LANG (CXX or C), COMPILER, SANITIZE_FLAGS
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
# A sanitized library needs the sanitizer runtime in the consumer's link too.
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/${EXAMPLE}" -B "${WORK_DIR}/build"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_${LANG}_COMPILER=${COMPILER}
    "-DCMAKE_${LANG}_FLAGS=${SANITIZE_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}")
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/${PROGRAM}")
