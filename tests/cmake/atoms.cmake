# atom_style mca, the force terms alone, the launcher, data files, the plugin route

mca_add_gtest(test_atom_style_mca test_atom_style_mca.cpp)

# the force terms of pair mca alone (no LAMMPS instance, one process)
add_executable(test_mca_force_terms test_mca_force_terms.cpp)
target_link_libraries(test_mca_force_terms PRIVATE mca_common GTest::gtest GTest::gtest_main
                      mca_warnings)
target_include_directories(test_mca_force_terms PRIVATE ${CMAKE_SOURCE_DIR}/src-mca)
add_test(NAME test_mca_force_terms COMMAND test_mca_force_terms)
set_tests_properties(test_mca_force_terms PROPERTIES LABELS "unit")

# the launcher: lmp's command line, styles kept across clear
mca_add_cli_test(command_line_var_echo 1 0 "^n = 7$" -in command_line.in -var n 7 -echo screen)
mca_add_cli_test(command_line_var_echo 2 0 "^print \"n = \\$\\{n\\}\"$" -in command_line.in -var n 7 -echo screen)
foreach(np 1 2)
  mca_add_cli_test(clear_keeps_styles ${np} 0 "^styles after two clears OK$"
                   -in clear_keeps_styles.in -var data data/bonded4.data)
  mca_add_cli_test(read_bonds_explicit_fix ${np} 0 "^read_data OK$"
                   -in read_bonds.in -var data data/bonded4.data)
  mca_add_cli_test(read_bonds_plain ${np} 0 "^read_data OK$"
                   -in read_no_fix_keyword.in -var data data/bonded4.data)
endforeach()
add_test(NAME cli.log_file.np1
         COMMAND ${CLI}/run_case.sh 0 "^n = 3$" --file ${CMAKE_CURRENT_BINARY_DIR}/log.cli "^n = 3$" --
                 $<TARGET_FILE:lmp_mca> -in ${CLI}/command_line.in -var n 3
                 -log ${CMAKE_CURRENT_BINARY_DIR}/log.cli)
set_tests_properties(cli.log_file.np1 PROPERTIES LABELS "cli;np1" ENVIRONMENT "${MCA_TEST_ENV}")

# bad input of atom_style mca and of data files, named in the error
foreach(np 1 2)
  mca_launcher(${np} launcher)
  mca_add_cli_test(style_maxbond_zero ${np} 1 "${E}atom_style mca: maxbond must be between 1 and 512, got 0"
                   -in bad_style.in -var args "maxbond 0")
  mca_add_cli_test(style_maxbond_text ${np} 1 "${E}atom_style mca: maxbond must be an integer, got 'many'"
                   -in bad_style.in -var args "maxbond many")
  mca_add_cli_test(style_maxbond_missing ${np} 1 "${E}atom_style mca: keyword maxbond needs a value"
                   -in bad_style.in -var args "maxbond")
  mca_add_cli_test(style_unknown_keyword ${np} 1 "${E}atom_style mca: unknown keyword 'bonds' \\(allowed: maxbond\\)"
                   -in bad_style.in -var args "bonds 3")
  mca_add_cli_test(data_short_atoms_line ${np} 1
                   "${E}read_data data/bad_atoms_line.data: line 3 of the Atoms section .* has 6 values, expected 7"
                   -in read_bonds.in -var data data/bad_atoms_line.data)
  mca_add_cli_test(data_short_bond_line ${np} 1
                   "${E}read_data: invalid MCA Bonds line '2 3 1 1.0 0 0': 6 values, expected 11 .* [(]or the first 7[)]"
                   -in read_bonds.in -var data data/bad_bond_line.data)
  mca_add_cli_test(data_bond_state ${np} 1 "${E}read_data: MCA Bonds line '3 4 9 1.0 0 0 0': state must be a sum of the bits 1 bonded, 2 contact, 4 was bonded, 16 breaking"
                   -in read_bonds.in -var data data/bad_bond_state.data)
  mca_add_cli_test(data_bond_r0 ${np} 1 "${E}read_data: MCA Bonds line '1 2 1 -1.0 0 0 0': r0 must be > 0"
                   -in read_bonds.in -var data data/bad_bond_r0.data)
  mca_add_cli_test(data_bond_unknown_atom ${np} 1 "${E}read_data: 1 of 6 MCA Bonds lines name an atom ID not in the system"
                   -in read_bonds.in -var data data/bad_bond_atom.data)
  mca_add_cli_test(data_bond_duplicate ${np} 1 "${E}read_data: atom 2 lists the same MCA bond partner twice"
                   -in read_bonds.in -var data data/bad_bond_duplicate.data)
  # header counts against the sections (LAMMPS: "Unknown identifier in data file")
  mca_add_cli_cases(data_counts ${np} read_bonds.in
      "data|data/bad_bond_count_small.data|read_data data/bad_bond_count_small.data: the header announces 4 mca bonds, the MCA Bonds section has 6 lines"
      "data|data/bad_bond_count_large.data|the header announces 8 mca bonds, the MCA Bonds section has 6 lines"
      "data|data/bad_atom_count_small.data|the header announces 3 atoms, the Atoms section has 4 lines"
      "data|data/bad_atom_count_large.data|the header announces 5 atoms, the Atoms section has 4 lines")
  # numbers: finite (LAMMPS 2021 reads 1e999 as infinity), numeric
  mca_add_cli_cases(data_values ${np} read_bonds.in
      "data|data/bad_bond_r0_inf.data|read_data: MCA Bonds line '1 2 1 1e999 0 0 0': r0 must be a finite number, got 1e999"
      "data|data/bad_bond_gamma_inf.data|read_data: MCA Bonds line '3 4 1 1.0 0 0 inf': gamma_z must be a number, got 'inf'"
      "data|data/bad_bond_text.data|read_data: MCA Bonds line '2 3 1 1.0 0 x 0': gamma_y must be a number, got 'x'")
  mca_add_cli_test(data_atom_diameter_inf ${np} 1
                   "${E}read_data data/bad_atom_diameter.data: line 2 of the Atoms section [(]'2 1 1e999 1.0 2.0 5.0 5.0'[)]: diameter must be a finite number, got 1e999"
                   -in read_bonds.in -var data data/bad_atom_diameter.data)
  # lmp -restart2data (write_data noinit: the entry count is summed when the section is written)
  add_test(NAME cli.restart2data.np${np}
           COMMAND ${CLI}/restart2data.sh np${np} ${launcher} -- $<TARGET_FILE:lmp_mca>)
  set_tests_properties(cli.restart2data.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 120
                       WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
  # delete_atoms (IDs compressed or kept) and reset_atom_ids keep the bond lists right
  foreach(kind "compress|compress yes|no" "keep|compress no|no" "reset|compress no|yes")
    string(REPLACE "|" ";" parts "${kind}")
    list(GET parts 0 name)
    list(GET parts 1 renumber)
    list(GET parts 2 reset)
    add_test(NAME cli.delete_atoms_${name}.np${np}
             COMMAND ${CLI}/delete_atoms.sh ${name}_np${np} ${renumber} ${reset}
                     ${launcher} -- $<TARGET_FILE:lmp_mca>)
    set_tests_properties(cli.delete_atoms_${name}.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 120
                         WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
  endforeach()
  # replicate: LAMMPS's own command cannot create atom_style mca; ours copies the bond lists,
  # bonds across periodic boundaries to the neighbouring copy
  if(np EQUAL 1)
    set(rep "2 2 1")
  else()
    set(rep "1 3 2")
  endif()
  add_test(NAME cli.replicate.np${np}
           COMMAND ${CLI}/replicate.sh np${np} ${rep}
                   ${launcher} -- $<TARGET_FILE:lmp_mca>)
  set_tests_properties(cli.replicate.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 120
                       WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
  mca_add_cli_test(replicate_sphere ${np} 0 "^natoms 192$" -in replicate_sphere.in)
  mca_add_cli_cases(replicate_args ${np} replicate.in
      "rep|0 1 1|replicate: the number of copies along x must be >= 1, got 0"
      "rep|2 2|replicate: expected nx ny nz, got 2 value[(]s[)]"
      "rep|2 1 1 bond/periodic|replicate with atom_style mca: unknown keyword 'bond/periodic' [(]allowed: bbox[)]")
  # a partly broken block, carved and replicated, continues bit for bit through a restart (with
  # a pore fluid), a data file, a restart file and lmp -restart2data
  add_test(NAME cli.roundtrip.np${np}
           COMMAND ${CLI}/roundtrip.sh np${np} ${launcher} -- $<TARGET_FILE:lmp_mca>)
  set_tests_properties(cli.roundtrip.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300
                       WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
  # the lists as a whole, checked at the first init after read_data (or read_restart)
  mca_add_cli_test(data_bond_lists_agree ${np} 0 "^bond lists OK$"
                   -in check_bonds.in -var data data/bonded4.data)
  mca_add_cli_cases(bond_lists ${np} check_bonds.in
      "data|data/bad_bond_partner.data|fix MCA_BONDS: the MCA bond lists read from the data or restart file disagree in 2 pair[(]s[)]: atom 3 lists partner 4, which does not list atom 3"
      "data|data/bad_bond_r0_sides.data|disagree in 1 pair[(]s[)]: the entries of atoms 3 and 4 for each other have different r0"
      "data|data/bad_bond_state_sides.data|disagree in 1 pair[(]s[)]: the entries of atoms 3 and 4 for each other have different states"
      "data|data/bad_bond_history_sides.data|disagree in 1 pair[(]s[)]: the entries of atoms 3 and 4 for each other have different histories")
  mca_add_cli_test(bond_out_of_range ${np} 1
                   "ERROR.*pair_style mca: bonded partner 4 of atom 3 [(]distance 5[)] is not in the neighbor list"
                   -in bond_range.in -var data data/bond_out_of_range.data)
  mca_add_cli_test(fix_bonds_not_first ${np} 1
                   "${E}fix bal [(]balance[)] acts before fix MCA_BONDS in pre_exchange. fix mca/bonds must be the first such fix"
                   -in fix_order.in)
  mca_add_cli_test(data_bond_list_overfull ${np} 1
                   "${E}read_data: atom 2 has more MCA Bonds entries than atom_style mca maxbond = 1"
                   -in read_bonds.in -var data data/bonded4.data -var maxbond 1)
endforeach()

# unfix MCA_BONDS: atom_style mca defines the fix again at the next init, write_data keeps the
# bonds (the file says 6 mca bonds, as the input)
foreach(np 1 2)
  mca_launcher(${np} launcher)
  add_test(NAME cli.unfix_bonds_kept.np${np}
           COMMAND ${CLI}/run_case.sh 0
                   "WARNING: atom_style mca: fix MCA_BONDS [(]mca/bonds[)] was removed. defined again"
                   --file ${CLI}/tmp.unfix_bonds_np${np}.data "^6 mca bonds$" --
                   ${launcher} $<TARGET_FILE:lmp_mca>
                   -log none -in unfix_bonds.in -var data data/bonded4.data
                   -var out tmp.unfix_bonds_np${np}.data)
  set_tests_properties(cli.unfix_bonds_kept.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 60
                       WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
endforeach()
mca_add_cli_test(data_bond_beyond_box 1 1
                 "${E}fix MCA_BONDS: the periodic box is 10 long in x, less than twice the neighbor cutoff"
                 -in check_bonds.in -var data data/bond_long_r0.data)

# plugin route: needs a LAMMPS built with PKG_PLUGIN (scripts/build-lammps-plugin-host.sh)
set(MCA_PLUGIN_HOST_LMP "" CACHE FILEPATH "lmp of a LAMMPS with PKG_PLUGIN, same version")
if(MCA_PLUGIN_HOST_LMP AND NOT MCA_SANITIZE)
  foreach(np 1 2)
    add_test(NAME cli.plugin_load.np${np}
             COMMAND ${CLI}/run_case.sh 0 "^plugin route OK: 4 atoms, 6 bond entries$" --
                     ${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS} -np ${np} ${MCA_PLUGIN_HOST_LMP}
                     -log none -in plugin_load.in -var plugin $<TARGET_FILE:mca_plugin>
                     -var data data/bonded4.data)
    set_tests_properties(cli.plugin_load.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 60
                         WORKING_DIRECTORY ${CLI} LABELS "cli;plugin;np${np}")
    add_test(NAME cli.plugin_lbe.np${np}
             COMMAND ${CLI}/run_case.sh 0 "^plugin lbe OK" --
                     ${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS} -np ${np} ${MCA_PLUGIN_HOST_LMP}
                     -log none -in plugin_lbe.in -var plugin $<TARGET_FILE:mca_plugin>)
    set_tests_properties(cli.plugin_lbe.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 60
                         WORKING_DIRECTORY ${CLI} LABELS "cli;plugin;np${np}")
  endforeach()
elseif(NOT MCA_SANITIZE)
  message(STATUS "MCA_PLUGIN_HOST_LMP not set: plugin-load tests skipped")
endif()

# compute mca/bond/local and mca/fragment/atom: each bond one row on any number of ranks, the
# elastic forces of a stretched bar, 2 fragments after a cut (bond_output.in states the values)
foreach(np 1 2 4)
  mca_add_cli_test(bond_output ${np} 0 "^bond output OK$" -in bond_output.in)
endforeach()
# lmp_mca -h lists the package's styles before LAMMPS's help (every entry of the style table)
mca_add_cli_test(help_lists_styles 1 0 "^  compute  mca/fragment/atom    fragment ID" -h)

# Python: an input through the lammps_mca module, compute mca/atom read with numpy (LAMMPS's
# Python module, Debian's python3-lammps, drives the liblammps it was built for: only with that
# LAMMPS version; not in the sanitizer build, whose libasan would have to be preloaded)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import lammps; print(lammps.__version__)"
                OUTPUT_VARIABLE _py_lammps OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(_py_lammps STREQUAL LAMMPS_VERSION AND NOT MCA_SANITIZE)    # ASan must be the first library
  add_test(NAME python.lammps_mca
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_lammps_mca.py)
  set_tests_properties(python.lammps_mca PROPERTIES TIMEOUT 60 LABELS "python;np1"
                       PASS_REGULAR_EXPRESSION "lammps_mca python OK"
                       ENVIRONMENT "${MCA_TEST_ENV};PYTHONPATH=${CMAKE_BINARY_DIR}/python")
else()
  message(STATUS "python.lammps_mca test skipped: LAMMPS's Python module is version "
                 "'${_py_lammps}', this build's LAMMPS ${LAMMPS_VERSION} (Debian: python3-lammps)")
endif()
