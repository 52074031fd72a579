# lammps-mca test suite: GoogleTest binaries with in-process LAMMPS (1, 2, 4 MPI ranks)
# and command-line cases run through the lmp_mca launcher.  Two tiers: the default one
# (scripts/run-tests.sh, ctest -LE full) and the long validations labelled "full" (the examples
# against their references, the calibration tool, the settling bed against LIGGGHTS), which
# scripts/run-tests.sh --full adds.
find_package(GTest REQUIRED)
if(NOT Python3_Interpreter_FOUND)
  message(FATAL_ERROR "the tests need a python3 with numpy and matplotlib (Debian: python3-numpy "
                      "python3-matplotlib, installed by scripts/setup.sh; or -D MCA_PYTHON=...)")
endif()

set(MCA_MPIEXEC_FLAGS --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_uid STREQUAL "0")
  list(APPEND MCA_MPIEXEC_FLAGS --allow-run-as-root)
endif()
# ranks oversubscribe the cores here: let waiting ranks yield instead of spinning
set(MCA_TEST_ENV "OMPI_MCA_mpi_yield_when_idle=1" "MCA_PYTHON=${Python3_EXECUTABLE}")
if(MCA_SANITIZE)
  # Open MPI and LAMMPS keep allocations until exit; leaks are not what we check here
  list(APPEND MCA_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0"
                           "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# one file per area, helpers first; the order is the order of the tests
include(cmake/helpers.cmake)
include(cmake/atoms.cmake)
include(cmake/pair.cmake)
include(cmake/tools.cmake)
include(cmake/examples.cmake)
include(cmake/fluid.cmake)
include(cmake/crosscheck.cmake)
include(cmake/badinput.cmake)

# The sanitized build runs the pair loop about 25x slower (bulk_fcc: 1.6 s -> 41 s alone, over
# its 60 s limit when two tests share the cores): its limits are scaled, not the tests changed.
if(MCA_SANITIZE)
  get_property(_mca_tests DIRECTORY PROPERTY TESTS)
  foreach(_t IN LISTS _mca_tests)
    get_test_property(${_t} TIMEOUT _limit)
    if(_limit)
      math(EXPR _limit "${_limit} * 4")
      set_tests_properties(${_t} PROPERTIES TIMEOUT ${_limit})
    endif()
  endforeach()
  # the slowest there (250 s of a ~20 min tier) runs the code paths of its other rank counts:
  # the block's pair loop on 1 and 2 ranks (the plain and LAMMPS 2025 builds run all three; a
  # 1-rank case cannot be left out: it writes the reference the others are compared with)
  set_tests_properties(test_pair_mca_block.np4 PROPERTIES DISABLED TRUE)
endif()
