# fix lbe_d3q19: in-process tests, bad input, VTK output, the channel example

mca_add_gtest(test_fix_lbe_d3q19 test_fix_lbe_d3q19.cpp)
set_tests_properties(test_fix_lbe_d3q19.np1 PROPERTIES FIXTURES_SETUP lbe_vortex)
set_tests_properties(test_fix_lbe_d3q19.np2 test_fix_lbe_d3q19.np4 PROPERTIES
                     FIXTURES_REQUIRED lbe_vortex)
mca_add_gtest(test_lbe_psm test_lbe_psm.cpp)
set_tests_properties(test_lbe_psm.np1 PROPERTIES FIXTURES_SETUP lbe_psm)
set_tests_properties(test_lbe_psm.np2 test_lbe_psm.np4 PROPERTIES FIXTURES_REQUIRED lbe_psm)
mca_add_gtest(test_lbe_drag test_lbe_drag.cpp)
set_tests_properties(test_lbe_drag.np1 PROPERTIES FIXTURES_SETUP lbe_drag)
set_tests_properties(test_lbe_drag.np2 test_lbe_drag.np4 PROPERTIES FIXTURES_REQUIRED lbe_drag)
# a fluidised dense bed for 1e5 MD steps in each of four cases: the full tier (on the 2-core VM
# 50 s on 1 rank, 70 s on 2, 225 s on 4 oversubscribed)
mca_add_gtest(test_lbe_fluidised_bed test_lbe_fluidised_bed.cpp)
foreach(np 1 2 4)
  set_tests_properties(test_lbe_fluidised_bed.np${np} PROPERTIES LABELS "mpi;np${np};full"
                       TIMEOUT 900)
endforeach()

# fix lbe_d3q19: bad input named in the error
foreach(np 1 2)
  set(cases
      "box|0 4 0 4 0 8.5|box length 8.5 in z is not an integer number of dx = 1"
      "args|dx 1.0 rho 1.0 nu -0.1 wall zlo wall zhi|fix lbe_d3q19: nu must be > 0, got -0.1"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi swirl 3|unknown keyword 'swirl'"
      "args|dx 1.0 rho 1.0 nu 0.1 wall xlo wall zlo wall zhi|wall xlo is on a periodic dimension"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo|dimension z is not periodic: name walls zlo and zhi"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi velocity 0 0 1|wall zhi may only move tangentially"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi collision mrt|collision must be bgk or trt, got mrt"
      "args|dx 1.0 nu 0.1 wall zlo wall zhi|dx, rho and nu are required"
      "args|dx 1.0 rho 1.0 nu 0.1 nevery 0 wall zlo wall zhi|nevery must be >= 1, got 0"
      "dt|0.5|timestep changed since the fix was defined"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi couple ibm|couple must be none, psm or drag, got ibm"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi couple psm subcells 0|subcells must be between 1 and 32, got 0"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi couple psm|couple psm requires atoms with radius, omega and torque"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi pressure no|keyword pressure applies to couple psm or drag only"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi couple drag pressure maybe|pressure must be yes or no, got maybe"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi couple psm displace no|keyword displace applies to couple drag only"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi couple drag displace 1|displace must be yes or no, got 1"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi couple psm implicit no|keyword implicit applies to couple drag only .the drag exchange of unresolved automata."
      "args|dx 1.0 rho 1.0 nu 0.1 mach_max 0|fix lbe_d3q19: mach_max must be a finite number > 0, got 0"
      "args|dx 1.0 rho 1.0 nu 0.1 guard maybe|fix lbe_d3q19: guard must be error or warn, got maybe"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi force v_nothing 0 0|variable nothing for force x does not exist"
      "args|dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi force 0 0 v_atomic|variable atomic for force z is not equal-style")
  mca_add_cli_cases(lbe ${np} lbe_case.in ${cases})
  mca_add_cli_test(lbe_not_finite ${np} 1
                   "${E}fix lbe_d3q19: rho must be a finite number, got 1e999"
                   -in lbe_case.in -var args "dx 1.0 rho 1e999 nu 0.1 wall zlo wall zhi")
  mca_add_cli_cases(lbe_psm ${np} lbe_psm_case.in
      "comm|vel no cutoff 4|couple psm requires ghost velocities: use comm_modify vel yes"
      "comm|vel yes cutoff 1.5|ghost cutoff 1.5 is less than the largest radius [+] dx/2 [+] skin/2 = 1.65")
  mca_add_cli_test(lbe_psm_ok ${np} 0 "^lbe psm case OK$" -in lbe_psm_case.in)
  mca_add_cli_test(lbe_drag_ok ${np} 0 "^lbe psm case OK$" -in lbe_psm_case.in -var mode drag)
  # drag coupling: an automaton of 3 dx puts 1.77 cells of solid onto each of its 8 nodes
  mca_add_cli_test(lbe_drag_overfilled ${np} 1
                   "${E}fix lbe_d3q19 couple drag: the automata spread more solid volume onto a fluid node than its cell holds [(]porosity -0.767, taken as 0. largest automaton diameter 3 dx[)]"
                   -in lbe_psm_case.in -var mode drag -var diam 3.0)
  mca_add_cli_test(lbe_drag_response ${np} 0
                   "WARNING: fix lbe_d3q19 couple drag: automaton response time m / [(]C V_p[)] = 0.13"
                   -in lbe_psm_case.in -var mode drag -var diam 0.5 -var extra "implicit no")
  mca_add_cli_test(lbe_drag_late_force ${np} 0
                   "WARNING: fix lbe_d3q19 couple drag implicit yes: fix push [(]addforce[)] is defined after fix lb"
                   -in lbe_psm_case.in -var mode drag -var diam 0.5
                   -var after "fix push all addforce 0 0 -1e-6")
  mca_add_cli_test(lbe_drag_cutoff ${np} 1
                   "${E}fix lbe_d3q19 couple drag: ghost cutoff 1 is less than dx [+] skin/2 = 1.15"
                   -in lbe_psm_case.in -var mode drag -var diam 0.5 -var comm "vel yes cutoff 1.0")
  mca_add_cli_test(lbe_drag_wall_cutoff ${np} 1
                   "${E}fix lbe_d3q19 couple drag: ghost cutoff 1.5 is less than 1.5 dx [+] skin/2 = 1.65 [(]pressure gradient next to a wall[)]"
                   -in lbe_psm_case.in -var mode drag -var diam 0.5 -var comm "vel yes cutoff 1.5"
                   -var bound "p p f" -var walls "wall zlo wall zhi")
  mca_add_cli_test(lbe_drag_wall_nopressure ${np} 0 "^lbe psm case OK$"
                   -in lbe_psm_case.in -var mode drag -var diam 0.5 -var comm "vel yes cutoff 1.5"
                   -var bound "p p f" -var walls "wall zlo wall zhi" -var extra "pressure no")
  mca_add_cli_test(lbe_ok ${np} 0 "^lbe case OK$" -in lbe_case.in)
  # guards: a body force that accelerates the fluid past the lattice's speed stops the run at
  # the first fluid step above mach_max (lattice Mach 1.3 at step 3); guard warn says so once
  mca_add_cli_test(lbe_mach_guard ${np} 1
                   "${E}fix lbe_d3q19: the lattice Mach number 1.3 exceeds mach_max 1 at step 3: the fluid is unstable"
                   -in lbe_case.in -var bound "p p p" -var nrun 20
                   -var args "dx 1.0 rho 1.0 nu 0.1 force 0.3 0 0")
  mca_add_cli_test(lbe_mach_guard_warn ${np} 0
                   "^WARNING: fix lbe_d3q19: the lattice Mach number 1.3 exceeds mach_max 1 at step 3.*guard warn: the run goes on"
                   -in lbe_case.in -var bound "p p p" -var nrun 2000
                   -var args "dx 1.0 rho 1.0 nu 0.1 force 0.3 0 0 guard warn")
endforeach()
mca_add_cli_test(lbe_tau_warning 1 0 "WARNING: fix lbe_d3q19: tau = 0.5003 is close to 1/2"
                 -in lbe_case.in -var args "dx 1.0 rho 1.0 nu 0.0001 wall zlo wall zhi")
mca_add_cli_test(lbe_triclinic 1 1 "${E}fix lbe_d3q19 requires an orthogonal box"
                 -in lbe_case.in -var shape prism -var box "0 4 0 4 0 8 1 0 0")
# VTK output read back with the standard library: pieces tile the box, Poiseuille profile
string(JOIN " " MCA_MPIEXEC_FLAGS_STRING ${MCA_MPIEXEC_FLAGS})
foreach(np 1 2 4)
  add_test(NAME cli.lbe_vtk.np${np}
           COMMAND sh -c "${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS_STRING} -np ${np} $<TARGET_FILE:lmp_mca> -log none -screen none -in ${CLI}/lbe_case.in -var nrun 400 -var args 'dx 1.0 rho 1.0 nu 0.1 force 1e-6 0 0 wall zlo wall zhi vtk 400 vtk_np${np}' && ${Python3_EXECUTABLE} ${CLI}/check_vtk.py vtk_np${np}.400.pvti 1.0")
  set_tests_properties(cli.lbe_vtk.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 60 LABELS "cli;np${np}"
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PASS_REGULAR_EXPRESSION "^VTK OK"
                       ENVIRONMENT "${MCA_TEST_ENV}")
endforeach()
# the automata in the VTK output and the collection file (fluid part 0, automata part 1): every
# automaton once with the values of a dump at the same step, the collection continued through a
# restart (tests/cli/check_vtk_automata.py)
foreach(np 1 2 4)
  set(_lmp "${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS_STRING} -np ${np} $<TARGET_FILE:lmp_mca> -log none -screen none -in ${CLI}/lbe_vtk_automata.in -var prefix tmp.vtk_automata_np${np}")
  add_test(NAME cli.lbe_vtk_automata.np${np}
           COMMAND sh -c "rm -f tmp.vtk_automata_np${np}.* && ${_lmp} -var part 1 && ${_lmp} -var part 2 && ${Python3_EXECUTABLE} ${CLI}/check_vtk_automata.py tmp.vtk_automata_np${np} 4")
  set_tests_properties(cli.lbe_vtk_automata.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 60
                       LABELS "cli;np${np}" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       PASS_REGULAR_EXPRESSION "^VTK automata OK" ENVIRONMENT "${MCA_TEST_ENV}")
endforeach()
# the same without a coupling (couple none: no per-atom array to write), on 2 ranks
set(_lmp "${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS_STRING} -np 2 $<TARGET_FILE:lmp_mca> -log none -screen none -in ${CLI}/lbe_vtk_automata.in -var prefix tmp.vtk_uncoupled -var couple none")
add_test(NAME cli.lbe_vtk_uncoupled.np2
         COMMAND sh -c "rm -f tmp.vtk_uncoupled.* && ${_lmp} -var part 1 && ${_lmp} -var part 2 && ${Python3_EXECUTABLE} ${CLI}/check_vtk_automata.py tmp.vtk_uncoupled 4 uncoupled")
set_tests_properties(cli.lbe_vtk_uncoupled.np2 PROPERTIES PROCESSORS 2 TIMEOUT 60 LABELS "cli;np2"
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     PASS_REGULAR_EXPRESSION "^VTK automata OK" ENVIRONMENT "${MCA_TEST_ENV}")

# the channel example: TRT nodes on the Poiseuille parabola to round-off at steady state
add_test(NAME example.channel
         COMMAND sh -c "MCA_PLOT_ARGS='--check 1e-10' ${CMAKE_SOURCE_DIR}/examples/channel/run.sh $<TARGET_FILE:lmp_mca> -log none -screen none")
set_tests_properties(example.channel PROPERTIES LABELS "example" TIMEOUT 300
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} ENVIRONMENT "${MCA_TEST_ENV}")
mca_add_cli_test(lbe_drag_overfilled_warn 1 0
                 "^WARNING: fix lbe_d3q19 couple drag: the automata spread more solid volume .*[(]guard warn: the run goes on[)]"
                 -in lbe_psm_case.in -var mode drag -var diam 3.0 -var extra "guard warn")
# the box grows during the run (boundary m): the lattice no longer fits it
foreach(np 1 2)
  mca_add_cli_test(lbe_box_change ${np} 1
                   "${E}fix lbe_d3q19: the box or its decomposition changed during the run [(]step 1. box now 0 0 0 to 8 8 8.0008[)]"
                   -in lbe_box_change.in)
endforeach()
mca_add_cli_test(lbe_box_change_warn 1 0
                 "^WARNING: fix lbe_d3q19: the box or its decomposition changed during the run .*[(]guard warn: the run goes on[)]"
                 -in lbe_box_change.in -var guard warn)

# restart across rank counts: written on 2 ranks, continued on 1 and 4 exactly as unsplit runs
# (the fluid file NAME.lbe in global node order, MPI-IO); without the file: a clear error
add_test(NAME cli.lbe_restart_ranks
         COMMAND ${CLI}/lbe_restart.sh ranks ${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS} --
                 $<TARGET_FILE:lmp_mca>)
set_tests_properties(cli.lbe_restart_ranks PROPERTIES PROCESSORS 4 TIMEOUT 120
                     WORKING_DIRECTORY ${CLI} LABELS "cli;np4" ENVIRONMENT "${MCA_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "lbe restart across rank counts OK")
