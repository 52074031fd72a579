# pair_style mca: in-process tests and bad input of pair_style / pair_coeff / mca_bonds

mca_add_gtest(test_pair_mca test_pair_mca.cpp)
mca_add_gtest(test_pair_mca_block test_pair_mca_block.cpp)
mca_add_gtest(test_pair_mca_strength test_pair_mca_strength.cpp)
# the 1-rank run writes the reference that the 2- and 4-rank runs compare with
set_tests_properties(test_pair_mca_block.np1 PROPERTIES FIXTURES_SETUP mca_pulled_bar)
set_tests_properties(test_pair_mca_block.np2 test_pair_mca_block.np4 PROPERTIES
                     FIXTURES_REQUIRED mca_pulled_bar)

# pair_style mca / pair_coeff / material files / mca_bonds: bad input named in the error
foreach(np 1 2)
  mca_launcher(${np} launcher)
  set(cases
      "coeff|1 1 eps_max 0.1 chi 5|pair_coeff mca: types 1 1 have no coefficients yet: missing required keyword k"
      "coeff|1 1 k 10|pair_coeff mca: types 1 1 have no coefficients yet: missing required keyword eps_max"
      "coeff|1 1 k -1 eps_max 0.1|pair_coeff mca: k must be > 0, got -1"
      "coeff|1 1 k 10 eps_max 0|pair_coeff mca: eps_max must be > 0, got 0"
      "coeff|1 1 k 10 eps_max 0.1 chi -2|pair_coeff mca: chi must be >= 0, got -2"
      "coeff|1 1 k 10 eps_max 0.1 foo 3|pair_coeff mca: unknown keyword 'foo'"
      "coeff|1 1 k 10 eps_max 0.1 chi|pair_coeff mca: keyword chi needs a value"
      "coeff|1 1|pair_coeff mca: expected 'I J k K eps_max E"
      "coeff|1 1 k 10 eps_max 0.1 mu_r -1|pair_coeff mca: mu_r must be >= 0, got -1"
      "coeff|1 1 k 10 eps_max 0.1 break maybe|pair_coeff mca: break must be strain, bond, stress or mohr, got maybe"
      "coeff|1 1 k 10 eps_max 0.1 break bond c 5|pair_coeff mca 1 1: break bond needs keyword sigma_t"
      "coeff|1 1 k 10 eps_max 0.1 break stress sigma_t 5 sigma_c 2|pair_coeff mca 1 1: break stress needs sigma_c >= sigma_t, got 2 < 5"
      "coeff|1 1 k 10 eps_max 0.1 sigma_t 5|pair_coeff mca 1 1: keyword sigma_t applies to break bond, stress or mohr only [(]this pair: break strain[)]"
      "coeff|1 1 k 10 eps_max 0.1 break mohr sigma_t 5 phi 20|pair_coeff mca 1 1: break mohr needs keyword c"
      "coeff|1 1 k 10 eps_max 0.1 break mohr c 5|pair_coeff mca 1 1: break mohr needs keyword sigma_t"
      "coeff|1 1 k 10 eps_max 0.1 break mohr sigma_t 5 c 5 sigma_c 9|pair_coeff mca 1 1: keyword sigma_c applies to break stress only [(]this pair: break mohr[)]"
      "coeff|1 1 k 10 eps_max 0.1 break stress sigma_t 5 sigma_c 9 phi 20|pair_coeff mca 1 1: keyword phi applies to break bond or mohr only [(]this pair: break stress[)]"
      "coeff|1 1 k 10 eps_max 0.1 break mohr sigma_t 5 c 5 phi 90|pair_coeff mca: phi must be < 90 [(]degrees[)], got 90"
      "coeff|1 1 k 10 eps_max 0.1 break bond sigma_t 5 c 5 phi 95|pair_coeff mca: phi must be < 90 [(]degrees[)], got 95"
      "pstyle|solid_fraction 1.5|pair_style mca: solid_fraction must be > 0 and <= 1, got 1.5"
      "coeff|1 3 k 10 eps_max 0.1|Numeric index 3 is out of bounds"
      "coeff|* * file nosuchfile.mca clay|pair_coeff mca file: cannot open 'nosuchfile.mca'"
      "coeff|* * file data/bad_material.mca clay|pair_coeff mca file data/bad_material.mca line 2: k must be > 0, got 0"
      "style|sphere|mca_bonds requires atom_style mca"
      "vel|no|pair_style mca requires ghost velocities: use comm_modify vel yes"
      "pstyle|rebond maybe|pair_style mca: rebond must be no or yes, got maybe"
      "pstyle|guard maybe|pair_style mca: guard must be error or warn, got maybe"
      "pstyle|guard|pair_style mca: keyword guard needs error or warn"
      "pstyle|foo|pair_style mca: unknown keyword 'foo' [(]allowed: rebond solid_fraction guard[)]"
      "bonds|create all all|mca_bonds create: missing required keyword tol"
      "bonds|create all all tol 0.06|mca_bonds create: tol 0.06 must be < eps_max 0.05"
      "bonds|create all all tol -1|mca_bonds create: tol must be >= 0, got -1"
      "bonds|create all all tol 0.01 r0 middle|mca_bonds create: r0 must be current or contact, got middle"
      "bonds|explode all all|mca_bonds: unknown mode 'explode' [(]allowed: create break[)]"
      "bonds|create all nogroup tol 0.01|mca_bonds: group nogroup does not exist")
  mca_add_cli_cases(pair ${np} pair_case.in ${cases})
  # an overflowing number (LAMMPS 2021's own parser takes it as inf, 2025's refuses it unnamed)
  mca_add_cli_test(pair_coeff_not_finite ${np} 1
                   "${E}pair_coeff mca: eps_max must be a finite number, got 1e999"
                   -in pair_case.in -var coeff "1 1 k 10 eps_max 1e999")
  foreach(kw "bonds|create all all tol 1e999|mca_bonds create: tol" "pstyle|solid_fraction 1e999|pair_style mca: solid_fraction")
    string(REPLACE "|" ";" parts "${kw}")
    list(GET parts 0 var)
    list(GET parts 1 value)
    list(GET parts 2 what)
    string(MAKE_C_IDENTIFIER "${var}" tag)
    mca_add_cli_test(not_finite_${tag} ${np} 1
                     "${E}${what} must be a finite number, got 1e999"
                     -in pair_case.in -var ${var} "${value}")
  endforeach()
  mca_add_cli_test(pair_material_file ${np} 0 "^case OK$" -in pair_case.in -var units si
                   -var dt 1e-5 -var coeff "* * file ../../potentials/soil.mca loam"
                   -var bonds "create all all tol 0.0002")
  # material files: SI (their UNITS: tag) under units si only; names and mixes defined once
  mca_add_cli_test(pair_material_unknown ${np} 1 "${E}pair_coeff mca file: material 'granite' [(]type 1[)] not in"
                   -in pair_case.in -var units si -var coeff "* * file ../../potentials/soil.mca granite")
  mca_add_cli_test(pair_material_tol ${np} 1 "${E}mca_bonds create: tol 0.01 must be < eps_max 0.001078"
                   -in pair_case.in -var units si -var coeff "* * file ../../potentials/soil.mca clay")
  foreach(units lj cgs metal)
    mca_add_cli_test(pair_material_units_${units} ${np} 1
                     "${E}pair_coeff mca file ../../potentials/soil.mca: its values are in units si [(]the UNITS: tag of its first line[)], this input uses units ${units}"
                     -in pair_case.in -var units ${units} -var coeff "* * file ../../potentials/soil.mca clay")
  endforeach()
  mca_add_cli_test(pair_material_no_names ${np} 1
                   "${E}pair_coeff mca file: expected 'pair_coeff [*] [*] file FILE MAT1 ... MAT1' [(]a file name, then one material name or NULL per atom type[)]"
                   -in pair_case.in -var units si -var coeff "* * file")
  # a partial pair_coeff after a material file reaches the mixed pair too (k: the geometric
  # mean of clay's and loam's, sqrt(49203.7 * 83854.1) = 64233.4)
  add_test(NAME cli.pair_partial_mixed.np${np}
           COMMAND ${CLI}/run_case.sh 0 "" --file ${CLI}/tmp.pair_partial_np${np}.data
                   "^1 2 k 64233.4[0-9]* eps_max 0.000386609[0-9]* chi [0-9.e+]* eta 0 g "
                   -- ${launcher} $<TARGET_FILE:lmp_mca>
                   -log none -in pair_partial.in -var name tmp.pair_partial_np${np}.data)
  set_tests_properties(cli.pair_partial_mixed.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 60
                       WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
  mca_add_cli_test(pair_material_duplicate ${np} 1
                   "${E}pair_coeff mca file data/duplicate_material.mca line 4: material 'clay' is defined again [(]first on line 2[)]"
                   -in pair_case.in -var units si -var coeff "* * file data/duplicate_material.mca clay")
  mca_add_cli_test(pair_material_duplicate_mix ${np} 1
                   "${E}pair_coeff mca file data/duplicate_mix.mca line 5: mix sand clay is defined again [(]first on line 4[)]"
                   -in pair_case.in -var units si -var coeff "* * file data/duplicate_mix.mca clay")
endforeach()
# the bulk cells of tools/mca_calibrate.py (tools/virtual/in.bulk) on a bonded fcc lattice
# against its exact elastic constants (normal and shear springs, volume force): 1e-3
foreach(np 1 2)
  mca_add_cli_test(bulk_fcc ${np} 0 "^bulk fcc OK$" -in bulk_fcc.in -var tag np${np})
endforeach()
mca_add_cli_test(pair_timestep_warning 1 0 "^WARNING: pair_style mca: timestep 0.1 exceeds 0.0321"
                 -in pair_case.in -var dt 0.1)
# guards: a time step above the stability limit 2 / w_max stops the run (at setup, and at the
# next neighbor list build when fix dt/reset lets dt grow); a non-finite force or torque stops
# it at once, naming the atom; guard warn turns both into one warning each
foreach(np 1 2)
  mca_add_cli_test(pair_timestep_unstable ${np} 1
                   "${E}pair_style mca: timestep 0.11 at step 0 exceeds the stability limit 0.1023 = 2 / w_max"
                   -in pair_case.in -var dt 0.11)
  mca_add_cli_test(pair_timestep_grows ${np} 1
                   "${E}pair_style mca: timestep 0.5 at step 1 exceeds the stability limit 0.1023"
                   -in pair_dt_reset.in)
  mca_add_cli_test(pair_blowup ${np} 1
                   "^ERROR( on proc 0)?: pair_style mca: non-finite force or torque on atom 1 at step 0 .*angular velocity 0 0 inf[)]: the run has blown up"
                   -in pair_blowup.in)
endforeach()
mca_add_cli_test(pair_timestep_guard_warn 1 0
                 "^WARNING: pair_style mca: timestep 0.5 exceeds 0.03215 .* and its stability limit 2 / w_max = 0.1023 [(]guard warn[)]"
                 -in pair_case.in -var dt 0.5 -var pstyle "guard warn")
# mca_bonds create: touching decided beyond round-off (tol 0 on an exact lattice bonded 1224 of
# 1536 touching pairs); bonds kept at an overlap larger than their breaking elongation warn
foreach(np 1 2)
  mca_add_cli_test(bonds_tol0_lattice ${np} 0 "^mca_bonds create: 1536 bonds created$" -in bond_lattice.in)
endforeach()
mca_add_cli_test(bonds_overlap_warning 1 0
                 "^WARNING: mca_bonds create: 1 bonds join automata that overlap by more than the bond's breaking elongation eps_max r0 [(]largest overlap 23.1 % of R_i [+] R_j[)]"
                 -in pair_case.in -var diameter 1.3)
mca_add_cli_test(pair_blowup_guard_warn 1 0 "^WARNING: pair_style mca: non-finite force .*guard warn: the run goes on"
                 -in pair_blowup.in -var pstyle "guard warn")
