# SPDX-License-Identifier: MIT
# libelfric_c: the C API (capi/elfric.h), a shared library over the static elfric; exported as elfric::c.
add_library(elfric_c SHARED elfric_c.cpp elfric_vector_c.cpp)
add_library(elfric::c ALIAS elfric_c)
target_sources(elfric_c PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES elfric.h)
target_include_directories(elfric_c PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(elfric_c PRIVATE elfric)
target_compile_options(elfric_c PRIVATE ${ELFRIC_WARNINGS})
# Only the elfric_* functions are exported (ELFRIC_API); the C++ library stays inside.
set_target_properties(elfric_c PROPERTIES EXPORT_NAME c OUTPUT_NAME elfric_c VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR} CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS elfric_c EXPORT elfricTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/elfric)
