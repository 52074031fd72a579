# tools acting on the automata: fix mca/mesh (STL meshes)

mca_add_gtest(test_fix_mca_mesh test_fix_mca_mesh.cpp)
set_tests_properties(test_fix_mca_mesh.np1 PROPERTIES FIXTURES_SETUP mca_mesh_row)
set_tests_properties(test_fix_mca_mesh.np2 test_fix_mca_mesh.np4 PROPERTIES
                     FIXTURES_REQUIRED mca_mesh_row)

# examples/tillage/make_blade.py: a curved blade of 8 facets along its profile, read back with
# its vertices shared (2 x 9 along the two long edges)
mca_add_cli_test(mesh_make_blade 1 0 "fix mca/mesh: 16 triangles, 18 vertices from tmp.blade.stl"
                 -in mesh_case.in -var args "file tmp.blade.stl type 1" -var prepare
                 "shell ../../examples/tillage/make_blade.py tmp.blade.stl --rake 60 --radius 0.04 --segments 8")
# the tillage example with its blade as a mesh (-var tool mesh) on a small bed; its side views
# draw the mesh (dump image ... fix mesh type), on one and two ranks (~6 s); the sanitized build
# runs one rank only (3 min there)
set(_tillage_mesh_ranks 1 2)
if(MCA_SANITIZE)
  set(_tillage_mesh_ranks 1)
endif()
foreach(np ${_tillage_mesh_ranks})
  mca_add_cli_test(tillage_mesh ${np} 0 "fix mca/mesh: 2 triangles, 4 vertices from tmp.tillage_mesh_np${np}.blade.stl"
                   -in ../../examples/tillage/in.tillage -var potfile ../../potentials/soil.mca
                   -var common ../../examples/common -var nx 12 -var nz 6 -var ndepth 2
                   -var travel 1 -var tool mesh -var prefix tmp.tillage_mesh_np${np})
  set_tests_properties(cli.tillage_mesh.np${np} PROPERTIES TIMEOUT 150)
endforeach()

# the HTML user guide builds without a warning (broken references, unknown pages, bad markup);
# -E: every page read again (the saved environment would skip the unchanged ones, and a warning
# of a page read by an earlier run would not show again)
if(NOT SPHINX_BUILD)
  message(FATAL_ERROR "the tests build the HTML pages: sphinx-build not found (Debian: "
                      "python3-sphinx, installed by scripts/setup.sh)")
endif()
add_test(NAME doc.html COMMAND ${SPHINX_BUILD} -E -W --keep-going -q -b html -d
                               ${CMAKE_CURRENT_BINARY_DIR}/doc-doctrees ${CMAKE_SOURCE_DIR}/doc
                               ${CMAKE_CURRENT_BINARY_DIR}/doc-html)
set_tests_properties(doc.html PROPERTIES TIMEOUT 300 LABELS "doc")

# the user guide's howto (doc/howto_first_soil.rst): its two inputs run as written, with their
# own checks (platen force balance, modulus against the clay set, restart continuity)
foreach(np 1 2)
  mca_launcher(${np} _launcher)
  add_test(NAME cli.howto.np${np} COMMAND ${CLI}/howto.sh np${np} ${_launcher} -- $<TARGET_FILE:lmp_mca>)
  set_tests_properties(cli.howto.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300
                       WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}"
                       PASS_REGULAR_EXPRESSION "howto OK")
endforeach()

# the solver of the strength calibration (tools/mca_calibrate.py --strength) on a specimen model
# with other sensitivities than its starting ones: the model's root within 8 iterations
add_test(NAME python.envelope_solver
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_envelope_solver.py)
set_tests_properties(python.envelope_solver PROPERTIES TIMEOUT 60 LABELS "python;np1"
                     PASS_REGULAR_EXPRESSION "envelope solver OK")
