# helpers of the test definitions (included first by tests/CMakeLists.txt)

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

# mca_launcher(NP VAR): the command line that starts a program on NP ranks - mpiexec for 2 or
# more; one rank runs the program itself (an MPI singleton: the same library, without the
# seconds mpiexec spends starting and stopping)
function(mca_launcher np var)
  if(np EQUAL 1)
    set(${var} "" PARENT_SCOPE)
  else()
    set(${var} ${MPIEXEC_EXECUTABLE} ${MCA_MPIEXEC_FLAGS} -np ${np} PARENT_SCOPE)
  endif()
endfunction()

# mca_add_cli_test(NAME NP RC REGEX ARGS...) : `lmp_mca -log none ARGS` on NP ranks must exit
# with RC and print a line matching REGEX (error cases: the message names the problem)
set(CLI ${CMAKE_CURRENT_SOURCE_DIR}/cli)
function(mca_add_cli_test name np rc regex)
  mca_launcher(${np} launcher)
  add_test(NAME cli.${name}.np${np}
           COMMAND ${CLI}/run_case.sh ${rc} ${regex} -- ${launcher} $<TARGET_FILE:lmp_mca>
                   -log none ${ARGN})
  set_tests_properties(cli.${name}.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 60
                       WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
endfunction()

# bad input: LAMMPS error (exit code 1, never a crash or hang) whose message names the problem
set(E "^ERROR: ")

# mca_add_cli_cases(PREFIX NP INPUT "VAR|VALUE|MESSAGE" ...): INPUT run with -var VAR VALUE must
# fail with an error containing MESSAGE
function(mca_add_cli_cases prefix np input)
  foreach(case ${ARGN})
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 var)
    list(GET parts 1 value)
    list(GET parts 2 message)
    string(MAKE_C_IDENTIFIER "${var}_${value}" tag)
    mca_add_cli_test(${prefix}_${tag} ${np} 1 "${E}.*${message}" -in ${input} -var ${var} "${value}")
  endforeach()
endfunction()
