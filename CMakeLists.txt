cmake_minimum_required(VERSION 3.25)
project(rlvsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RLVSIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(RLVSIM_SANITIZE)
  # No recovery: an UBSan finding aborts the test that hit it, so it cannot pass silently.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
# libFuzzer target fuzz/config_fuzzer (clang only; scripts/run_fuzz.sh). Every
# library is instrumented for coverage, ASan and UBSan; with RLVSIM_SANITIZE in
# the same build folder the test suite shares those libraries.
option(RLVSIM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(RLVSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RLVSIM_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# ---- Dependencies: Debian 12 packages only, no downloads --------------------
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS
  cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# FindHDF5 (module mode): pkg-config would pick the MPI build that
# libsundials-dev pulls in; the module finds the serial h5cc wrapper.
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(doctest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# libxml2 (libxml2-dev) for the DAVE-ML (AIAA S-119) reader in io/: maintained,
# namespace-aware, and it keeps each element's source line for error messages.
find_package(LibXml2 REQUIRED)
# NLopt's C++ build (libnlopt-cxx-dev): its config sits in cmake/nlopt_cxx,
# beside the C-only cmake/nlopt, so the suffix picks it.
find_package(NLopt 2.7 REQUIRED CONFIG PATH_SUFFIXES nlopt_cxx NO_DEFAULT_PATH
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake /usr/lib/cmake)
# MPI (libopenmpi-dev) for `mpirun -n K rlvsim montecarlo` (app/campaign_mpi.h).
# Only the rlvsim program links it; the libraries, tests and benchmarks do not.
# Without it, rlvsim builds and refuses to run a campaign under mpirun.
find_package(MPI COMPONENTS C)

# ---- Version string: git describe, taken at every build ----------------------
# cmake/git_version.cmake writes the header at configure time and again at
# every build (target rlvsim_version), touching it only when the text changes.
# Every generated header lives under generated/rlvsim/, so an include names it
# "rlvsim/..." and cannot be mistaken for a source file.
set(RLVSIM_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set(RLVSIM_VERSION_HEADER ${RLVSIM_GENERATED_DIR}/rlvsim/version.h)
set(RLVSIM_VERSION_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${RLVSIM_VERSION_HEADER}
  -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/git_version.cmake)
execute_process(COMMAND ${RLVSIM_VERSION_COMMAND})
add_custom_target(rlvsim_version COMMAND ${RLVSIM_VERSION_COMMAND} BYPRODUCTS ${RLVSIM_VERSION_HEADER}
  COMMENT "rlvsim version from git describe" VERBATIM)

# The default job of `rlvsim run` (no CONFIG), embedded in the binary.
# Its data files are read from the source tree's config/wbrv (or $RLVSIM_DATA_DIR).
set(RLVSIM_DEFAULT_CONFIG_FILE ${CMAKE_SOURCE_DIR}/config/wbrv/mission.json)
set(RLVSIM_DEFAULT_CONFIG_NAME "config/wbrv/mission.json")
set(RLVSIM_DEFAULT_DATA_DIR ${CMAKE_SOURCE_DIR}/config/wbrv)
file(READ ${RLVSIM_DEFAULT_CONFIG_FILE} RLVSIM_DEFAULT_CONFIG_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RLVSIM_DEFAULT_CONFIG_FILE})
configure_file(${CMAKE_SOURCE_DIR}/cmake/default_config.h.in
  ${RLVSIM_GENERATED_DIR}/rlvsim/default_config.h @ONLY)

# The plotting scripts of `rlvsim plot` (runs and campaigns) and `rlvsim
# compare --plot`, embedded so the binary runs anywhere.
foreach(pair "plot_run.py;plot_script.h;RLVSIM_PLOT_SCRIPT"
             "plot_campaign.py;campaign_plot_script.h;RLVSIM_CAMPAIGN_PLOT_SCRIPT"
             "plot_compare.py;compare_plot_script.h;RLVSIM_COMPARE_PLOT_SCRIPT")
  list(GET pair 0 script)
  list(GET pair 1 header)
  list(GET pair 2 variable)
  file(READ ${CMAKE_SOURCE_DIR}/app/${script} ${variable})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/${script})
  configure_file(${CMAKE_SOURCE_DIR}/cmake/${header}.in ${RLVSIM_GENERATED_DIR}/rlvsim/${header} @ONLY)
endforeach()

add_library(rlvsim_generated INTERFACE)
target_include_directories(rlvsim_generated INTERFACE ${RLVSIM_GENERATED_DIR})
add_dependencies(rlvsim_generated rlvsim_version)

set(RLVSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# ---- Libraries, one per layer (dependencies point downwards) ------------------
# Each layer exposes only its own folder: its include directory is a folder
# of the build tree holding one link to the layer's sources, so a source can
# include a header only of a layer it links (the compiler keeps the layering;
# scripts/check_layering.py states the allowed edges and checks them in CI).
# docs/architecture.md draws the graph.
function(rlvsim_layer_includes target scope folder)
  string(REPLACE "/" "_" tag ${folder})
  set(root ${CMAKE_BINARY_DIR}/include/${tag})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${folder})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} ${scope} ${root})
endfunction()

# rlvsim_layer(NAME FOLDER DEPENDS...): a static library of FOLDER/*.cpp.
function(rlvsim_layer name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${folder}/*.cpp)
  add_library(${name} STATIC ${sources})
  rlvsim_layer_includes(${name} PUBLIC ${folder})
  target_link_libraries(${name} PUBLIC ${ARGN})
  target_compile_options(${name} PRIVATE ${RLVSIM_WARNINGS})
endfunction()

# model/   : physics, knows no integrator and no file format
# solvers/ : integrators for any f(t, y) with events, no flight physics
# io/      : config reader, tables from files, HDF5/CSV readers and writers
# sim/     : rooms that compose models into systems and run them
rlvsim_layer(rlvsim_model model Eigen3::Eigen)
rlvsim_layer(rlvsim_solvers solvers
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint Eigen3::Eigen fmt::fmt)
# Bit for bit SUNDIALS' vector arithmetic: a * x + y must not become an FMA
# (solvers/eigen_serial_vector_ops.h).
set_source_files_properties(${CMAKE_SOURCE_DIR}/solvers/eigen_serial_vector_ops.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
rlvsim_layer(rlvsim_io io rlvsim_model rlvsim_generated ${HDF5_LIBRARIES}
  nlohmann_json::nlohmann_json fmt::fmt LibXml2::LibXml2)
target_include_directories(rlvsim_io PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(rlvsim_io PUBLIC ${HDF5_DEFINITIONS})

# The rooms of sim/ (docs/architecture.md):
# config    : the JSON sections parsed into immutable config structs
# core      : what every flying system shares (environment, signals, rigid-body blocks)
# generic   : the generic staged 6-DOF vehicle of the NESC cases
# daveml    : a vehicle assembled from DAVE-ML (AIAA S-119) models
# mission   : the WBRV mission, 6-DOF and point mass
# run       : a job: config -> system -> integrator -> recorder -> file
# campaign  : Monte Carlo dispersions, campaigns and their driver
# reference : the point-mass steering optimiser and trajectory comparisons
rlvsim_layer(rlvsim_sim_config sim/config rlvsim_io rlvsim_model rlvsim_solvers)
rlvsim_layer(rlvsim_sim_core sim/core rlvsim_sim_config)
rlvsim_layer(rlvsim_sim_generic sim/generic rlvsim_sim_core)
rlvsim_layer(rlvsim_sim_daveml sim/daveml rlvsim_sim_core)
rlvsim_layer(rlvsim_sim_mission sim/mission rlvsim_sim_core)
rlvsim_layer(rlvsim_sim_run sim/run rlvsim_sim_mission rlvsim_sim_generic rlvsim_sim_daveml rlvsim_generated)
rlvsim_layer(rlvsim_sim_campaign sim/campaign rlvsim_sim_run)
rlvsim_layer(rlvsim_sim_reference sim/reference rlvsim_sim_mission rlvsim_generated NLopt::nlopt_cxx)
add_library(rlvsim_sim INTERFACE)
target_link_libraries(rlvsim_sim INTERFACE rlvsim_sim_campaign rlvsim_sim_reference)

option(RLVSIM_BUILD_TESTS "Build the test suite (tests/)" ON)
option(RLVSIM_BUILD_BENCHMARKS "Build the benchmarks (bench/)" ON)

# ---- Command-line program (thin: parses arguments, calls sim/) ----------------
file(GLOB RLVSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(rlvsim ${RLVSIM_APP_SOURCES})
rlvsim_layer_includes(rlvsim PRIVATE app)
target_link_libraries(rlvsim PRIVATE rlvsim_sim rlvsim_generated CLI11::CLI11)
target_compile_options(rlvsim PRIVATE ${RLVSIM_WARNINGS})
if(MPI_C_FOUND)
  target_link_libraries(rlvsim PRIVATE MPI::MPI_C)
  target_compile_definitions(rlvsim PRIVATE RLVSIM_HAVE_MPI=1)
else()
  message(STATUS "rlvsim: no MPI found (libopenmpi-dev): montecarlo runs on threads only")
endif()

# ---- Validation programs -------------------------------------------------------
add_executable(nesc_compare ${CMAKE_SOURCE_DIR}/validation/nesc_compare.cpp)
target_link_libraries(nesc_compare PRIVATE rlvsim_sim CLI11::CLI11)

# ---- Install: the program, the default mission's data and the plot scripts -------
include(GNUInstallDirs)
install(TARGETS rlvsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/config/wbrv DESTINATION ${CMAKE_INSTALL_DATADIR}/rlvsim/config)
install(FILES ${CMAKE_SOURCE_DIR}/app/plot_run.py ${CMAKE_SOURCE_DIR}/app/plot_campaign.py
  ${CMAKE_SOURCE_DIR}/app/plot_compare.py DESTINATION ${CMAKE_INSTALL_DATADIR}/rlvsim/scripts)

# ---- Benchmarks (not part of the test suite) -----------------------------------
if(RLVSIM_BUILD_BENCHMARKS)
  file(GLOB RLVSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${RLVSIM_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    rlvsim_layer_includes(${name} PRIVATE bench)
    target_link_libraries(${name} PRIVATE rlvsim_sim CLI11::CLI11)
    target_compile_definitions(${name} PRIVATE RLVSIM_SOURCE_DIR_BENCH="${CMAKE_SOURCE_DIR}")
  endforeach()
endif()

# ---- Fuzz targets (RLVSIM_FUZZ; not part of the test suite) ----------------------
if(RLVSIM_FUZZ)
  add_executable(config_fuzzer ${CMAKE_SOURCE_DIR}/fuzz/config_fuzzer.cpp)
  target_link_libraries(config_fuzzer PRIVATE rlvsim_sim)
  target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(config_fuzzer PRIVATE RLVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# ---- Tests: one doctest executable per test file, mirrored tree -----------------
# Target name: the path under tests/ with / as _ (tests/sim/run/job_errors_test.cpp
# is sim_run_job_errors_test). Labels (ctest -L): unit (seconds, the inner
# loop), mission (whole flights), process (the rlvsim program as a process),
# validation (NESC check cases); tests/labels.cmake assigns them.
if(RLVSIM_BUILD_TESTS)
  enable_testing()
  include(${CMAKE_SOURCE_DIR}/tests/labels.cmake)
  add_library(rlvsim_doctest_main STATIC ${CMAKE_SOURCE_DIR}/tests/doctest_main.cpp)
  target_link_libraries(rlvsim_doctest_main PUBLIC doctest::doctest)
  rlvsim_layer_includes(rlvsim_doctest_main PUBLIC tests)
  file(GLOB_RECURSE RLVSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cpp)
  foreach(src ${RLVSIM_TEST_SOURCES})
    file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/tests ${src})
    string(REGEX REPLACE "\\.cpp$" "" rel ${rel})
    string(REPLACE "/" "_" target ${rel})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE rlvsim_sim rlvsim_doctest_main)
    target_compile_definitions(${target} PRIVATE
      RLVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      RLVSIM_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
      RLVSIM_BINARY="${CMAKE_BINARY_DIR}/rlvsim")
    add_test(NAME ${target} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    rlvsim_test_label(${target} label timeout)
    # 77: a test case skipped because ../shared is absent (tests/shared_data.h).
    set_tests_properties(${target} PROPERTIES SKIP_RETURN_CODE 77 LABELS ${label} TIMEOUT ${timeout})
  endforeach()
endif()
