# lammps-mca: Movable Cellular Automata + D3Q19 lattice Boltzmann for LAMMPS
cmake_minimum_required(VERSION 3.16)
project(lammps-mca VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MCA_WERROR "Treat warnings in lammps-mca's own code as errors" OFF)
option(MCA_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MCA_BUILD_TESTS "Build the test suite" ON)

include(GNUInstallDirs)

# ---------------------------------------------------------------- LAMMPS
# The library and its public headers (Debian: liblammps-dev), plus the full source
# header tree of exactly the same version (scripts/setup.sh fetches Debian's source).
find_package(LAMMPS CONFIG REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(NOT LAMMPS_SOURCE_DIR)
  execute_process(COMMAND dpkg-query -W -f=\${source:Version} liblammps0
                  OUTPUT_VARIABLE _deb_version RESULT_VARIABLE _deb_rc ERROR_QUIET)
  if(_deb_rc EQUAL 0 AND _deb_version)
    if(DEFINED ENV{LAMMPS_MCA_CACHE})
      set(_cache "$ENV{LAMMPS_MCA_CACHE}")
    else()
      set(_cache "$ENV{HOME}/.cache/lammps-mca")
    endif()
    set(_guess "${_cache}/lammps-${_deb_version}/src")
  endif()
  set(LAMMPS_SOURCE_DIR "${_guess}" CACHE PATH "LAMMPS source tree 'src' matching the library")
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/atom_vec.h" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/version.h")
  message(FATAL_ERROR "LAMMPS source headers not found in '${LAMMPS_SOURCE_DIR}'.\n"
    "Run scripts/setup.sh (fetches the Debian source matching liblammps0), or pass "
    "-D LAMMPS_SOURCE_DIR=/path/to/lammps/src of the tree your LAMMPS library was built from.")
endif()

# version of the header tree (version.h: #define LAMMPS_VERSION "29 Sep 2021") as YYYYMMDD
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _vline REGEX "LAMMPS_VERSION")
string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _vmatch "${_vline}")
set(_day ${CMAKE_MATCH_1})
set(_mon ${CMAKE_MATCH_2})
set(_year ${CMAKE_MATCH_3})
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months "${_mon}" _mi)
math(EXPR _mi "${_mi} + 1")
math(EXPR MCA_LAMMPS_VERSION "${_year} * 10000 + ${_mi} * 100 + ${_day}")
if(NOT MCA_LAMMPS_VERSION STREQUAL LAMMPS_VERSION)
  message(FATAL_ERROR "LAMMPS header tree ${LAMMPS_SOURCE_DIR} is version ${MCA_LAMMPS_VERSION} "
    "but the LAMMPS library found (${LAMMPS_DIR}) is version ${LAMMPS_VERSION}: they must match.")
endif()

# the installed public headers must be byte-identical to the source tree's
get_target_property(_lmp_incs LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
foreach(_inc ${_lmp_incs})
  file(GLOB _hdrs "${_inc}/*.h")
  foreach(_h ${_hdrs})
    get_filename_component(_name "${_h}" NAME)
    file(SHA256 "${_h}" _a)
    if(EXISTS "${LAMMPS_SOURCE_DIR}/${_name}")
      file(SHA256 "${LAMMPS_SOURCE_DIR}/${_name}" _b)
    else()
      set(_b missing)
    endif()
    if(NOT _a STREQUAL _b)
      message(FATAL_ERROR "Installed LAMMPS header ${_h} differs from ${LAMMPS_SOURCE_DIR}/${_name}:"
        " the source tree is not the one the library was built from.")
    endif()
  endforeach()
endforeach()
get_target_property(_lmp_defs LAMMPS::lammps INTERFACE_COMPILE_DEFINITIONS)
if(NOT "${_lmp_defs}" MATCHES "LAMMPS_SMALLBIG")
  message(FATAL_ERROR "lammps-mca expects a LAMMPS library built with -DLAMMPS_SMALLBIG "
    "(found definitions: ${_lmp_defs})")
endif()
message(STATUS "LAMMPS ${LAMMPS_VERSION}: library ${LAMMPS_DIR}, headers ${LAMMPS_SOURCE_DIR}")

# usage requirements shared by everything that includes LAMMPS headers: the ABI of the library
# (-DLAMMPS_SMALLBIG, no MPI C++ bindings; LAMMPS_EXCEPTIONS would change the size of Error)
add_library(mca_lammps_headers INTERFACE)
target_include_directories(mca_lammps_headers SYSTEM INTERFACE "${LAMMPS_SOURCE_DIR}"
                           ${MPI_CXX_INCLUDE_DIRS})
target_compile_definitions(mca_lammps_headers INTERFACE LAMMPS_SMALLBIG OMPI_SKIP_MPICXX=1
                           MPICH_SKIP_MPICXX=1 MCA_LAMMPS_VERSION=${MCA_LAMMPS_VERSION})
target_link_libraries(mca_lammps_headers INTERFACE Eigen3::Eigen)
# `omp simd` loop pragmas (vector reductions in the lattice kernels); no OpenMP runtime
target_compile_options(mca_lammps_headers INTERFACE -fopenmp-simd)

add_library(mca_warnings INTERFACE)
target_compile_options(mca_warnings INTERFACE -Wall -Wextra -Wnon-virtual-dtor
                       $<$<BOOL:${MCA_WERROR}>:-Werror>)
if(MCA_SANITIZE)
  target_compile_options(mca_warnings INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mca_warnings INTERFACE -fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------- our styles
# Layers, each including only the ones below it:
#   src-common/   the LAMMPS version compatibility header
#   src-mca/      the automata: atom style, pair style, bond commands, compute
#   src-lbe-fix/  the lattice Boltzmann fluid and its couplings to the automata
#   src-app/      style registry, read_data wrapper, launcher, plugin entry, clear hook
# (enforced: each layer's objects see only the include folders of the layers below)
add_library(mca_common INTERFACE)
target_include_directories(mca_common INTERFACE src-common)
target_link_libraries(mca_common INTERFACE mca_lammps_headers)
add_library(mca_automata OBJECT
  src-mca/atom_vec_mca.cpp
  src-mca/compute_mca_atom.cpp
  src-mca/compute_mca_bond_local.cpp
  src-mca/compute_mca_fragment_atom.cpp
  src-mca/fix_mca_bonds.cpp
  src-mca/fix_mca_mesh.cpp
  src-mca/mca_bonds.cpp
  src-mca/pair_mca.cpp
  src-mca/pair_mca_coeff.cpp)
target_include_directories(mca_automata PUBLIC src-mca)
add_library(mca_fluid OBJECT
  src-lbe-fix/fix_lbe_d3q19.cpp
  src-lbe-fix/fix_lbe_d3q19_output.cpp
  src-lbe-fix/lbe_coupling.cpp
  src-lbe-fix/lbe_coupling_psm.cpp
  src-lbe-fix/lbe_coupling_drag.cpp)
target_include_directories(mca_fluid PUBLIC src-lbe-fix)
add_library(mca_app OBJECT src-app/mca_styles.cpp src-app/read_data_mca.cpp src-app/atom_ids_mca.cpp
  src-app/replicate_mca.cpp)
target_include_directories(mca_app PUBLIC src-app)
target_link_libraries(mca_app PRIVATE mca_automata mca_fluid)
foreach(_layer mca_automata mca_fluid mca_app)
  target_link_libraries(${_layer} PUBLIC mca_common PRIVATE mca_warnings)
endforeach()
set(MCA_INCLUDE_DIRS src-common src-mca src-lbe-fix src-app)
set(MCA_OBJECTS $<TARGET_OBJECTS:mca_automata> $<TARGET_OBJECTS:mca_fluid>
                $<TARGET_OBJECTS:mca_app>)

# compiled once, linked into the shared library and into the plugin
add_library(lammps_mca SHARED ${MCA_OBJECTS})
foreach(_dir ${MCA_INCLUDE_DIRS})
  target_include_directories(lammps_mca PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${_dir}>)
endforeach()
target_link_libraries(lammps_mca PUBLIC mca_lammps_headers LAMMPS::lammps MPI::MPI_CXX
                      PRIVATE mca_warnings)
set_target_properties(lammps_mca PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

# executables that keep our styles across `clear` (lmp_mca, tests): they define and export
# LAMMPS::post_create (see mca_clear_hook.cpp)
add_library(mca_clear_hook OBJECT src-app/mca_clear_hook.cpp)
target_link_libraries(mca_clear_hook PUBLIC mca_lammps_headers PRIVATE mca_warnings)
target_include_directories(mca_clear_hook PRIVATE src-app)
target_link_libraries(mca_clear_hook INTERFACE ${CMAKE_DL_LIBS})
target_link_options(mca_clear_hook INTERFACE
  "LINKER:--dynamic-list=${CMAKE_CURRENT_SOURCE_DIR}/cmake/lmp_mca.dynlist")

# the launcher: lmp with our styles
add_executable(lmp_mca src-app/lmp_mca.cpp $<TARGET_OBJECTS:mca_clear_hook>)
target_link_libraries(lmp_mca PRIVATE lammps_mca mca_clear_hook mca_warnings)

# the plugin for LAMMPS builds with PKG_PLUGIN; resolves LAMMPS and MPI from its host
add_library(mca_plugin MODULE src-app/mca_plugin.cpp ${MCA_OBJECTS})
target_link_libraries(mca_plugin PRIVATE mca_lammps_headers mca_warnings)
target_include_directories(mca_plugin PRIVATE ${MCA_INCLUDE_DIRS})
target_link_options(mca_plugin PRIVATE "LINKER:-z,nodelete")
set_target_properties(mca_plugin PROPERTIES PREFIX "" OUTPUT_NAME mcaplugin)

# installed: our library next to the launcher, and the LAMMPS library we linked when it is not
# in a system folder (a LAMMPS built from source has the same soname as Debian's)
set_target_properties(lmp_mca lammps_mca PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}" INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS lmp_mca RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS lammps_mca LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS mca_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lammps-mca)
install(DIRECTORY potentials/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lammps-mca/potentials)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lammps-mca/examples)
install(DIRECTORY doc/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Python: python/lammps_mca (LAMMPS's own Python module with the styles registered) in
# build/python and in share/lammps-mca/python, each with the path of its liblammps_mca.so
configure_file(python/lammps_mca/__init__.py ${CMAKE_BINARY_DIR}/python/lammps_mca/__init__.py
               COPYONLY)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/python/lammps_mca/_paths.py
     CONTENT "# written by CMake: the liblammps_mca.so of this build\nLIBRARY = \"$<TARGET_FILE:lammps_mca>\"\n")
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/python-install/_paths.py
     CONTENT "# written by CMake: the installed liblammps_mca.so\nLIBRARY = \"${CMAKE_INSTALL_FULL_LIBDIR}/$<TARGET_FILE_NAME:lammps_mca>\"\n")
install(FILES python/lammps_mca/__init__.py ${CMAKE_BINARY_DIR}/python-install/_paths.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/lammps-mca/python/lammps_mca)

# the Python of the analysis scripts (examples, calibration tool, cross-checks): the first
# python3 on the search path that has numpy and matplotlib, so that a pyenv or virtual
# environment without them is passed over (-D MCA_PYTHON=... picks one)
function(mca_python_has_plot_modules ok exe)
  execute_process(COMMAND "${exe}" -c "import numpy, matplotlib" RESULT_VARIABLE rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    set(${ok} FALSE PARENT_SCOPE)
  endif()
endfunction()
find_program(MCA_PYTHON NAMES python3 NAMES_PER_DIR VALIDATOR mca_python_has_plot_modules
             DOC "python3 with numpy and matplotlib for the examples, tools and cross-checks")
if(MCA_PYTHON)
  set(Python3_EXECUTABLE "${MCA_PYTHON}")
  find_package(Python3 COMPONENTS Interpreter)
endif()

# the HTML user guide (doc/, Sphinx: Debian python3-sphinx): cmake --build build --target doc
find_program(SPHINX_BUILD sphinx-build DOC "Sphinx, for the HTML pages of doc/")
if(SPHINX_BUILD)
  add_custom_target(doc COMMAND ${SPHINX_BUILD} -q -b html ${CMAKE_CURRENT_SOURCE_DIR}/doc
                                ${CMAKE_BINARY_DIR}/doc/html
                    COMMENT "HTML pages in ${CMAKE_BINARY_DIR}/doc/html" VERBATIM)
endif()

if(MCA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# benchmarks (bench/): not tests; run bench/lbe_mlups.sh and bench/pair_cost.sh
add_executable(lbe_bench bench/lbe_bench.cpp)
target_link_libraries(lbe_bench PRIVATE lammps_mca mca_warnings)
