# the examples and the calibration tool (full size with their checks: label full; smoke size)

# an example run by its run.sh: NAME (label full) at its default size with the physics check
# given by CHECK_ENV, in build/tests/DIR; NAME.smoke in the default tier at a reduced size
# (SMOKE_ENV, SMOKE_ARGS) without the check, in build/tests/DIR-smoke: every input script and
# plot script of the example runs.  The sanitizer build runs only the smoke size (10x slower
# there), as a memory/UB test, in its full tier.
# the packing cache of examples/common/pack.lmp (-var pack_cache 1): packed once, kept, read
# back identical on the next run; on 1 and 2 ranks
foreach(np 1 2)
  mca_launcher(${np} _launcher)
  add_test(NAME cli.pack_cache.np${np}
           COMMAND ${CLI}/pack_cache.sh np${np} ${_launcher} -- $<TARGET_FILE:lmp_mca>)
  set_tests_properties(cli.pack_cache.np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 120
                       WORKING_DIRECTORY ${CLI} LABELS "cli;np${np}" ENVIRONMENT "${MCA_TEST_ENV}"
                       PASS_REGULAR_EXPRESSION "pack cache OK")
endforeach()

macro(mca_by_build out normal sanitize)
  if(NOT MCA_SANITIZE)
    set(${out} "${normal}")
  else()
    set(${out} "${sanitize}")
  endif()
endmacro()
function(mca_add_example name dir check_env smoke_env smoke_args timeout)
  set(run "${CMAKE_SOURCE_DIR}/examples/${dir}/run.sh $<TARGET_FILE:lmp_mca> -log none -screen none")
  if(NOT MCA_SANITIZE)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${dir})
    add_test(NAME ${name} COMMAND sh -c "${check_env} ${run}")
    set_tests_properties(${name} PROPERTIES LABELS "example;full" TIMEOUT ${timeout}
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${dir}
                         ENVIRONMENT "${MCA_TEST_ENV}")
    set(smoke_labels "example;smoke")
  else()
    set(smoke_labels "example;smoke;full")
  endif()
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${dir}-smoke)
  add_test(NAME ${name}.smoke COMMAND sh -c "${smoke_env} ${run} ${smoke_args}")
  set_tests_properties(${name}.smoke PROPERTIES LABELS "${smoke_labels}" TIMEOUT ${timeout}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${dir}-smoke
                       ENVIRONMENT "${MCA_TEST_ENV}")
endfunction()

# the main example at two rates: the extensometer modulus of the free specimen in compression
# against the free specimen's modulus in the clay set's calibration tension test (8.39 MPa;
# the bulk modulus of the set is 10.3 MPa: a free specimen's surface is softer).  Over four
# packings (seeds 4711, 11, 22, 33) compression gives 7.41-8.20 MPa (-11.6..-2.2 %, mean
# -6.8 %; the specimen is smaller, 8 x 8 x 16): 15 %.
mca_add_example(example.uniaxial uniaxial "MCA_PLOT_ARGS='--check-tension-modulus ${CMAKE_SOURCE_DIR}/potentials/soil.mca clay 0.15'"
                "MCA_RATES=0.6" "-var nx 6 -var nz 12 -var strain 0.002" 600)

# the calibration helper: calibrate clay on a small packing (8 x 8 x 16 mean diameters), then
# test the written coefficients on another packing (seed 2, the tension test loaded twice as
# slowly) and at twice the automaton diameter (seed 3, the coefficients rescaled by the
# size-scaling rule).  Bulk E and nu against the targets within 5 % and 0.03 (what the material
# file promises; measured +0.1 %, +0.004 and +1.5 %, +0.002: periodic cells of ~1100 automata
# scatter little); sigma_t of the free specimens within 15 % (-13.6 %, +5.9 %; free specimens of
# this size differ from packing to packing by about 6 % in strength, one standard deviation).
# a test of the calibration tool: COMMAND (shell) in build/tests/NAME after removing calib/
function(mca_add_tool_test name command labels timeout processors)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME ${name} COMMAND sh -c "rm -rf calib && ${command}")
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout}
                       PROCESSORS ${processors} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${name}
                       ENVIRONMENT "${MCA_TEST_ENV}")
endfunction()
function(mca_add_calibrate name calib_args verify_args verify2_args labels timeout)
  set(calibrate "${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/mca_calibrate.py --lmp $<TARGET_FILE:lmp_mca>")
  set(verify "--workdir calib --verify calib/clay.mca clay 10e6 0.4 8e3")
  mca_add_tool_test(${name} "${calibrate} --materials clay ${calib_args} --workdir calib --out calib/clay.mca && ${calibrate} ${verify_args} ${verify} && ${calibrate} ${verify2_args} ${verify}" "${labels}" ${timeout} 1)
endfunction()
# smoke size: a 5-cell specimen, short loading, no tolerance on the result
set(MCA_CALIB_SMOKE "--ncell 5 --transits 10 --tol-E 1 --tol-nu 1 --tol-sigma 1")
set(MCA_CALIB_TOL "--tol-E 0.05 --tol-nu 0.03 --tol-sigma 0.15")
if(NOT MCA_SANITIZE)
  mca_add_calibrate(tools.calibrate "--ncell 8"
                    "--ncell 8 --seed 2 --transits 60 ${MCA_CALIB_TOL}"
                    "--ncell 8 --seed 3 --diameter 0.01 ${MCA_CALIB_TOL}"
                    "example;full" 1200)
  mca_add_calibrate(tools.calibrate.smoke "${MCA_CALIB_SMOKE}" "${MCA_CALIB_SMOKE} --seed 2"
                    "${MCA_CALIB_SMOKE} --seed 3 --diameter 0.01" "example;smoke" 900)
else()
  mca_add_calibrate(tools.calibrate.smoke "${MCA_CALIB_SMOKE}" "${MCA_CALIB_SMOKE} --seed 2"
                    "${MCA_CALIB_SMOKE} --seed 3 --diameter 0.01" "example;smoke;full" 900)
endif()

# the strength calibration (--strength) at a small size (a 4-cell specimen at 0.6/s): two
# iterations averaged over two packings with zero tolerances must end with the tool's error after
# the second (the corrected envelope written and run), one on one packing with wide tolerances
# must write the file with its record.  Its solver is tested on a specimen model (python.envelope_solver); the
# clay it recorded in potentials/soil_mohr.mca is checked at full size by example.triaxial (seed
# 4711, the tool's first packing: c within 10 %, phi within 3 deg of the targets).
set(_smoke "${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/mca_calibrate.py --lmp $<TARGET_FILE:lmp_mca> --jobs 2 --workdir calib --strength ${CMAKE_SOURCE_DIR}/potentials/soil_mohr.mca clay 7.5e3 15.9e3 25 --nx 4 --rate 0.6 --confinements 0 25e3")
set(_smoke_cmd "${_smoke} --seeds 4711 11 --max-iter 2 --tol-sigma 0 --tol-c 0 --tol-phi 0 --out x.mca > two.txt 2>&1 || test $? -eq 1 && grep -q 'clay iteration 2:' two.txt && grep -q 'still outside the tolerances after 2 iteration' two.txt && ${_smoke} --seeds 4711 --max-iter 1 --tol-sigma 10 --tol-c 10 --tol-phi 90 --out clay.mca && grep -q 'strength calibrated by' clay.mca && echo 'strength smoke OK'")
if(NOT MCA_SANITIZE)
  mca_add_tool_test(tools.calibrate_strength.smoke "${_smoke_cmd}" "example;smoke" 600 2)
else()
  mca_add_tool_test(tools.calibrate_strength.smoke "${_smoke_cmd}" "example;smoke;full" 600 2)
endif()

# the Brazilian disc: mean stresses over the central cylinder (radius D/4) in the elastic stage
# against Hondros's arc-load solution averaged over the same cylinder; three packings (seeds
# 4711, 11, 22) scatter both components by up to 4.0 % of |sigma_zz| (the heterogeneity of a
# ~500-automaton region): 10 %.  The splitting stress against the maximum tensile strain
# criterion with the calibrated sigma_t and nu: -4.5, -7.3, -8.0 %, a continuum estimate for a
# discrete network: 25 %.
mca_add_example(example.brazilian brazilian "MCA_PLOT_ARGS='--check 0.10 0.25'"
                "" "-var nd 12 -var nt 3 -var squeeze 0.003" 1200)

# tillage: clay and sand beds cut by a rigid rough blade at 3 cm depth and 0.25 m/s, against
# the McKyes-Ali wedge model (plane strain) with c and phi from the example's own periodic direct
# shear tests of the same materials.  Steady mean draught (second half of the travel) over the
# residual-strength wedge with the measured heap: clay 0.64, 0.77, 0.63 (seeds 4711, 11, 22),
# sand 0.74, 0.76, 0.75; the planar wedge over-estimates a rough wall's passive force (log-spiral: ~0.63
# of it for delta = phi = 30 deg) and soil-cutting models are rated at +-20-30 % against
# measured draughts: 0.6..1.25.
mca_add_example(example.tillage tillage "MCA_PLOT_ARGS='--check 0.6 1.25'"
                "MCA_SHEAR_STRESSES='1e3 4e3' MCA_SHEAR_ARGS='-var nx 6 -var ny 4 -var nz 6 -var slip 0.1'"
                "-var nx 16 -var nz 8 -var ndepth 3 -var travel 2" 3600)

# seepage-induced failure (pair mca + fix lbe_d3q19 couple drag, water with the soil's
# permeability): the bonded layer's failure load against the maximum tensile strain criterion
# with its measured constrained modulus and the calibration tension test's strain at the peak
# (+24.5 %; +8.7 to +24.1 % over three packings in an earlier setup; a continuum estimate for a
# discrete network) and the Darcy fluxes against Ergun's (+9 %, +16 %: cell-scale porosity
# fluctuations of the random packing): 30 %; the sand's heave against Terzaghi (seepage load at
# zero effective stress +0.1 %, the fluid's hydraulic gradient -1.9 % of the critical): 5 %.
mca_add_example(example.seepage seepage "MCA_PLOT_ARGS='--check 0.3 --check-heave 0.05'"
                "" "-var nx 3 -var nlayer 4 -var nh 9 -var ramp_time 0.02" 1800)

# one-dimensional consolidation of a saturated elastic layer under a step load (couple drag,
# displace yes) against Terzaghi's series: the degree of consolidation at T_v = 0.1, 0.5, 1
# within 10 % (the issue's target; measured +4.6, +1.7, +0.7 %: the drained boundary is smeared
# over a lattice cell, 2 d) and the excess pore pressure of every row at T_v = 0.1, 0.2, 0.5, 1
# within 0.05 sigma of the isochrones (measured 0.035, 0.025, 0.013, 0.006); 2 ranks give the
# same curve to 1e-12 (measured once)
mca_add_example(example.consolidation consolidation "MCA_PLOT_ARGS='--check 0.10 0.05'"
                "" "-var nz 8 -var tvmax 0.3" 600)

# drained triaxial compression (potentials/soil_mohr.mca): the clay's Mohr-Coulomb fit of three
# tests (sigma_3 = 0, 25, 50 kPa) against the calibration targets c = 15.9 kPa, phi = 25 deg:
# 10 % and 3 deg (seed 4711 gives 16.8 kPa, 26.6 deg, seed 11 16.5 kPa, 25.2 deg; the test is of
# the stated specimen, other packings scatter by ~10 %).  q_u/sigma_t (measured 7.3) at least 6,
# the soil value the set targets.  Quasi-static: the unconfined strength at a 4x lower rate
# (0.01875/s) within 5 % (measured +0.5 %; the brittle peak of ~460 automata scatters by ~3 %
# between rates).  The sand's fit over sigma_3 = 25-100 kPa in the range of dense
# sands, phi 30-38 deg, and its intercept c below 10 kPa (a tenth of the largest sigma_3: a
# granular envelope is curved).
mca_add_example(example.triaxial triaxial
                "MCA_CLAY_SLOW_RATE=0.01875 MCA_PLOT_ARGS='--check-clay 15.9e3 25 0.10 3 --check-clay-ratio 6 --check-rate 0.05 --check-sand 30 38 10e3'"
                "MCA_CLAY_SIGMA3=25e3 MCA_SAND_SIGMA3=25e3" "-var nx 4 -var nz 8 -var rate 0.6" 1800)
# the two longest of the full tier (850 s and 590 s of its ~1400 s on the 2-core VM) start first:
# ctest runs a fresh build's tests in descending COST, otherwise in the order they were added
if(NOT MCA_SANITIZE)
  set_tests_properties(example.triaxial PROPERTIES COST 850)
  set_tests_properties(example.tillage PROPERTIES COST 590)
endif()
