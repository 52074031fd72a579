# tools acting on the automata: fix mca/mesh (STL meshes)

mca_add_gtest(test_fix_mca_mesh test_fix_mca_mesh.cpp)
set_tests_properties(test_fix_mca_mesh.np1 PROPERTIES FIXTURES_SETUP mca_mesh_row)
set_tests_properties(test_fix_mca_mesh.np2 test_fix_mca_mesh.np4 PROPERTIES
                     FIXTURES_REQUIRED mca_mesh_row)
