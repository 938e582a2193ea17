# SPDX-License-Identifier: MIT
# The elfric side only: elfric's headers and the system fmt 9, never a LAMMPS header. Built in
# every build, so that its tests run under the sanitizers too.
add_library(elfric_lammps_contact STATIC contact_model.cpp)
target_include_directories(elfric_lammps_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(elfric_lammps_contact PRIVATE elfric::elfric)
target_compile_options(elfric_lammps_contact PRIVATE ${ELFRIC_WARNINGS})

# elfric-lammps: LAMMPS (Debian's liblammps) plus pair_style elfric. Needs the headers that
# scripts/setup_lammps.sh copies from Debian's LAMMPS source package into ELFRIC_LAMMPS_HEADERS.
if(NOT ELFRIC_BUILD_LAMMPS OR NOT LAMMPS_FOUND)
  return()
endif()
set(ELFRIC_LAMMPS_HEADERS ${PROJECT_BINARY_DIR}/lammps-headers CACHE PATH
    "LAMMPS headers missing from liblammps-dev (exceptions.h, command.h, neigh_request.h, fix_neigh_history.h, fmt/)")
if(NOT EXISTS ${ELFRIC_LAMMPS_HEADERS}/fix_neigh_history.h OR NOT EXISTS ${ELFRIC_LAMMPS_HEADERS}/fmt/format.h)
  message(STATUS "elfric-lammps skipped: run scripts/setup_lammps.sh ${PROJECT_BINARY_DIR} (headers not in ${ELFRIC_LAMMPS_HEADERS})")
  return()
endif()
message(STATUS "elfric-lammps: LAMMPS ${LAMMPS_VERSION} with headers from ${ELFRIC_LAMMPS_HEADERS}")

# The LAMMPS side only: LAMMPS's headers and its bundled fmt 7 (found first on the include path).
add_executable(elfric_lammps main.cpp pair_elfric.cpp fix_elfric_history.cpp)
set_target_properties(elfric_lammps PROPERTIES OUTPUT_NAME elfric-lammps)
target_include_directories(elfric_lammps BEFORE PRIVATE ${ELFRIC_LAMMPS_HEADERS})
target_link_libraries(elfric_lammps PRIVATE elfric_lammps_contact LAMMPS::lammps)
target_compile_options(elfric_lammps PRIVATE ${ELFRIC_WARNINGS})
install(TARGETS elfric_lammps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
