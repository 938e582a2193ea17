# SPDX-License-Identifier: MIT
# elfric-lammps (issue 14): the oblique impact against elfric's scene (2D, and 3D with the plane of
# impact turned; both also with capacity exact), Chung & Ooi's two-sphere tests against `elfric chung-ooi`
# (issue 16), law winkler against the scene and against a plane atom, 2 MPI ranks against 1 (with its negative control) and write_restart/read_restart in 2D
# and 3D (fixed and exact memory), shear.in's energy balance against elfric's friction work, the
# refusals: Release build only (elfric-lammps is not built with sanitizers). The elfric side
# (contact_model, the exact store too) in every build.
add_executable(elfric_lammps_contact_tests test_contact_model.cpp)
target_link_libraries(elfric_lammps_contact_tests PRIVATE elfric_lammps_contact elfric::elfric Catch2::Catch2WithMain)
target_compile_options(elfric_lammps_contact_tests PRIVATE ${ELFRIC_WARNINGS})
catch_discover_tests(elfric_lammps_contact_tests TEST_PREFIX "lammps.")
if(NOT TARGET elfric_lammps)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
find_program(ELFRIC_MPIRUN NAMES mpirun)
set(impact_input ${PROJECT_SOURCE_DIR}/lammps/examples/impact.in)
set(impact_3d_input ${PROJECT_SOURCE_DIR}/lammps/examples/impact_3d.in)
# impact_3d.in's plane of impact turned in 3D (as impact_check.py's TURNED)
set(turned ax=0.3333333333333333 ay=0.6666666666666666 az=0.6666666666666666 dx=0.6666666666666666
    dy=0.3333333333333333 dz=-0.6666666666666666)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/impact_check.py)
if(Python3_FOUND AND TARGET elfric_cli)
  add_test(NAME lammps.impact_scene
           COMMAND ${Python3_EXECUTABLE} ${check} scene $<TARGET_FILE:elfric_cli> $<TARGET_FILE:elfric_lammps> ${impact_input})
  # capacity exact against the scene with exact memory; capacity 4 must merge where exact does not
  add_test(NAME lammps.exact_scene
           COMMAND ${Python3_EXECUTABLE} ${check} exact $<TARGET_FILE:elfric_cli> $<TARGET_FILE:elfric_lammps> ${impact_input})
  add_test(NAME lammps.exact_scene_3d
           COMMAND ${Python3_EXECUTABLE} ${check} exact3d $<TARGET_FILE:elfric_cli> $<TARGET_FILE:elfric_lammps> ${impact_3d_input})
  # -var law winkler (2D, 3D; exact memory and capacity 16) against `elfric impact --law winkler`
  add_test(NAME lammps.winkler_scene
           COMMAND ${Python3_EXECUTABLE} ${check} winkler $<TARGET_FILE:elfric_cli> $<TARGET_FILE:elfric_lammps>
                   ${impact_input} ${impact_3d_input})
  add_test(NAME lammps.impact_scene_3d
           COMMAND ${Python3_EXECUTABLE} ${check} scene3d $<TARGET_FILE:elfric_cli> $<TARGET_FILE:elfric_lammps> ${impact_3d_input})
endif()
if(Python3_FOUND AND TARGET elfric_cli)
  # Chung & Ooi (2011) tests 1 to 8 (spheres and rigid planes, Tsuji damping, spin) against `elfric chung-ooi`
  add_test(NAME lammps.chung_ooi
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/chung_ooi_check.py $<TARGET_FILE:elfric_cli>
                   $<TARGET_FILE:elfric_lammps> ${PROJECT_SOURCE_DIR}/lammps/examples/chung_ooi.in)
  # the same motions with spheres in 3D: the two-component engine, its frame, plane atoms and damping
  add_test(NAME lammps.chung_ooi_3d
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/chung_ooi_check.py $<TARGET_FILE:elfric_cli>
                   $<TARGET_FILE:elfric_lammps> ${PROJECT_SOURCE_DIR}/lammps/examples/chung_ooi.in --dimension 3)
endif()
if(Python3_FOUND AND TARGET elfric_cli)
  # pair_style elfric ... merge force_relative against `elfric impact --merge-rule force_relative`
  add_test(NAME lammps.merge_rule
           COMMAND ${Python3_EXECUTABLE} ${check} merge $<TARGET_FILE:elfric_cli> $<TARGET_FILE:elfric_lammps> ${impact_input})
endif()
if(Python3_FOUND)
  add_test(NAME lammps.restart COMMAND ${Python3_EXECUTABLE} ${check} restart $<TARGET_FILE:elfric_lammps> ${impact_input})
  # a restart file of another format or layout is refused by name
  add_test(NAME lammps.restart_stamp COMMAND ${Python3_EXECUTABLE} ${check} restart_stamp $<TARGET_FILE:elfric_lammps> ${impact_input})
  # the restart file keeps the merge rule (capacity 4: a merge on most loading steps)
  add_test(NAME lammps.restart_merge
           COMMAND ${Python3_EXECUTABLE} ${check} restart $<TARGET_FILE:elfric_lammps> ${impact_input} capacity=4 merge=force_relative)
  add_test(NAME lammps.restart_exact
           COMMAND ${Python3_EXECUTABLE} ${check} restart $<TARGET_FILE:elfric_lammps> ${impact_input} capacity=exact)
  add_test(NAME lammps.restart_exact_3d
           COMMAND ${Python3_EXECUTABLE} ${check} restart $<TARGET_FILE:elfric_lammps> ${impact_3d_input} ${turned} capacity=exact)
  add_test(NAME lammps.restart_3d
           COMMAND ${Python3_EXECUTABLE} ${check} restart $<TARGET_FILE:elfric_lammps> ${impact_3d_input} ${turned})
  # the restart file keeps the pair's normal law (winkler) and its stiffnesses
  add_test(NAME lammps.restart_winkler
           COMMAND ${Python3_EXECUTABLE} ${check} restart $<TARGET_FILE:elfric_lammps> ${impact_input} law=winkler)
endif()
if(Python3_FOUND AND ELFRIC_MPIRUN)
  add_test(NAME lammps.mpi_two_ranks
           COMMAND ${Python3_EXECUTABLE} ${check} mpi $<TARGET_FILE:elfric_lammps> ${impact_input} ${ELFRIC_MPIRUN})
  add_test(NAME lammps.mpi_two_ranks_exact
           COMMAND ${Python3_EXECUTABLE} ${check} mpi $<TARGET_FILE:elfric_lammps> ${impact_input} ${ELFRIC_MPIRUN} capacity=exact)
  add_test(NAME lammps.mpi_two_ranks_exact_3d
           COMMAND ${Python3_EXECUTABLE} ${check} mpi $<TARGET_FILE:elfric_lammps> ${impact_3d_input} ${ELFRIC_MPIRUN} ${turned} capacity=exact)
  add_test(NAME lammps.mpi_two_ranks_3d
           COMMAND ${Python3_EXECUTABLE} ${check} mpi $<TARGET_FILE:elfric_lammps> ${impact_3d_input} ${ELFRIC_MPIRUN} ${turned})
  add_test(NAME lammps.mpi_two_ranks_winkler
           COMMAND ${Python3_EXECUTABLE} ${check} mpi $<TARGET_FILE:elfric_lammps> ${impact_3d_input} ${ELFRIC_MPIRUN} ${turned} law=winkler)
endif()
if(Python3_FOUND)
  # shear.in's energy balance (boundary work, remap jumps, kinetic and stored energy) against
  # elfric's own friction work per cycle, and its negative controls
  add_test(NAME lammps.shear_energy
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/shear_energy_check.py $<TARGET_FILE:elfric_lammps>
                   ${PROJECT_SOURCE_DIR}/lammps/examples)
endif()
# law winkler against a plane atom: R* = r of the disc (negative control: two discs, r/2)
add_test(NAME lammps.winkler_plane
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/winkler_plane.sh $<TARGET_FILE:elfric_lammps>)
add_test(NAME lammps.refusals
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/refuses.sh $<TARGET_FILE:elfric_lammps>)
