# ---------------------------------------------------------------- cross-checks (issue 6)
# binary collisions: pair mca vs LAMMPS gran/hooke/history, LIGGGHTS 3.8 and the
# spring-dashpot / Coulomb solutions (tests/crosscheck/README.md has the parameter mapping)
find_program(LIGGGHTS_EXECUTABLE liggghts)
if(LIGGGHTS_EXECUTABLE)
  foreach(np 1 2)
    add_test(NAME crosscheck.collisions.np${np}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/crosscheck/collisions.py
                     --lmp-mca $<TARGET_FILE:lmp_mca> --liggghts ${LIGGGHTS_EXECUTABLE}
                     --mpiexec "${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS_STRING}" --np ${np})
    set_tests_properties(crosscheck.collisions.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 120
                         LABELS "crosscheck;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
  endforeach()
  # fix mca/mesh against LIGGGHTS's mesh wall (fix mesh/surface + wall/gran): oblique impacts
  # on an STL plate, inside a triangle and on the shared diagonal (tests/crosscheck/mesh_wall.py)
  add_test(NAME crosscheck.mesh_wall.np1
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/crosscheck/mesh_wall.py
                   --lmp-mca $<TARGET_FILE:lmp_mca> --liggghts ${LIGGGHTS_EXECUTABLE})
  set_tests_properties(crosscheck.mesh_wall.np1 PROPERTIES TIMEOUT 120
                       LABELS "crosscheck;np1" ENVIRONMENT "${MCA_TEST_ENV}")
  # settling bed of 1000 automata: packing fraction, coordination number, kinetic-energy decay
  # statistically equal to gran/hooke/history and LIGGGHTS over 4 seeds (12 runs, ~80 s of CPU;
  # tests/crosscheck/bed_README.md); not in the sanitizer build (too slow there)
  if(NOT MCA_SANITIZE)
    add_test(NAME crosscheck.bed_settle.np1
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/crosscheck/bed_settle.py
                     --lmp-mca $<TARGET_FILE:lmp_mca> --liggghts ${LIGGGHTS_EXECUTABLE}
                     --mpiexec "${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS_STRING}" --np 1 --jobs 2)
    set_tests_properties(crosscheck.bed_settle.np1 PROPERTIES PROCESSORS 2 TIMEOUT 900
                         LABELS "crosscheck;np1;full" ENVIRONMENT "${MCA_TEST_ENV}")
  endif()
else()
  message(STATUS "liggghts not found: crosscheck.collisions tests skipped")
endif()

# bonded moduli (cross-check 4): pair mca vs BPM bond_style bpm/spring on the same random
# bonded packing and on fcc (BPM with volume/factor: LAMMPS 4 Feb 2025)
if(EXISTS "${LAMMPS_SOURCE_DIR}/bond_bpm_spring.h" AND MCA_LAMMPS_VERSION GREATER_EQUAL 20250204)
  foreach(np 1 2)
    add_test(NAME crosscheck.bonded_moduli.np${np}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/crosscheck/bonded_moduli.py
                     --lmp $<TARGET_FILE:lmp_mca>
                     --mpiexec "${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS_STRING}" --np ${np})
    set_tests_properties(crosscheck.bonded_moduli.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300
                         LABELS "crosscheck;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
  endforeach()
else()
  message(STATUS "LAMMPS without BPM bpm/spring: crosscheck.bonded_moduli skipped")
endif()

# cross-check 5: fix lbe_d3q19 vs LATBOLTZ fix lb/fluid, plane Poiseuille (a LAMMPS with
# LATBOLTZ has fix_lb_fluid.h among its headers; the driver exits 77 = skipped without it)
if(EXISTS "${LAMMPS_SOURCE_DIR}/fix_lb_fluid.h")
  foreach(np 1 2)
    add_test(NAME crosscheck.fluid_channel.np${np}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/crosscheck/fluid_channel.py
                     --lmp $<TARGET_FILE:lmp_mca>
                     --mpiexec "${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS_STRING}" --np ${np})
    set_tests_properties(crosscheck.fluid_channel.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 180
                         SKIP_RETURN_CODE 77 LABELS "crosscheck;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
  endforeach()
else()
  message(STATUS "LAMMPS without LATBOLTZ: crosscheck.fluid_channel skipped")
endif()
