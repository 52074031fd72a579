# the bad-input suite (tests/badinput/cases.txt): every keyword of every style, every field of
# material and data files, each case an error whose message names what is wrong; on 1 and 2
# ranks (and under the sanitizers in the sanitizer build)
foreach(np 1 2)
  mca_launcher(${np} launcher)
  add_test(NAME badinput.np${np}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/badinput/run_cases.py ${np}
                   $<TARGET_FILE:lmp_mca> ${CMAKE_CURRENT_SOURCE_DIR}/badinput/cases.txt ${launcher})
  set_tests_properties(badinput.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 900
                       LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}")
endforeach()
