# lammps-mca test suite: GoogleTest binaries with in-process LAMMPS (1, 2, 4 MPI ranks)
# and command-line cases run through the lmp_mca launcher.
find_package(GTest REQUIRED)

set(MCA_MPIEXEC_FLAGS --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_uid STREQUAL "0")
  list(APPEND MCA_MPIEXEC_FLAGS --allow-run-as-root)
endif()
if(MCA_SANITIZE)
  # Open MPI and LAMMPS keep allocations until exit; leaks are not what we check here
  set(MCA_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0"
                   "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# mca_add_gtest(NAME source... ) : binary NAME, run on 1, 2 and 4 ranks
function(mca_add_gtest name)
  add_executable(${name} ${ARGN} mca_test_main.cpp $<TARGET_OBJECTS:mca_clear_hook>)
  target_link_libraries(${name} PRIVATE lammps_mca mca_clear_hook GTest::gtest mca_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(np 1 2 4)
    add_test(NAME ${name}.np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS} -np ${np} $<TARGET_FILE:${name}>
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${name}.np${np} PROPERTIES PROCESSORS ${np} LABELS "mpi;np${np}"
                         ENVIRONMENT "${MCA_TEST_ENV}")
  endforeach()
endfunction()

mca_add_gtest(test_atom_style_mca test_atom_style_mca.cpp)
