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
set(RLVSIM_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/rlvsim/version.h)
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
  ${CMAKE_BINARY_DIR}/generated/sim/default_config.h @ONLY)

# The plotting script of `rlvsim plot`, embedded so the binary runs anywhere.
file(READ ${CMAKE_SOURCE_DIR}/app/plot_run.py RLVSIM_PLOT_SCRIPT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/plot_run.py)
configure_file(${CMAKE_SOURCE_DIR}/cmake/plot_script.h.in
  ${CMAKE_BINARY_DIR}/generated/app/plot_script.h @ONLY)
# The plotting script of `rlvsim plot CAMPAIGN.h5` (Monte Carlo campaigns), embedded likewise.
file(READ ${CMAKE_SOURCE_DIR}/app/plot_campaign.py RLVSIM_CAMPAIGN_PLOT_SCRIPT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/plot_campaign.py)
configure_file(${CMAKE_SOURCE_DIR}/cmake/campaign_plot_script.h.in
  ${CMAKE_BINARY_DIR}/generated/app/campaign_plot_script.h @ONLY)
# The plotting script of `rlvsim compare --plot`, embedded likewise.
if(EXISTS ${CMAKE_SOURCE_DIR}/app/plot_compare.py)
  file(READ ${CMAKE_SOURCE_DIR}/app/plot_compare.py RLVSIM_COMPARE_PLOT_SCRIPT)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/plot_compare.py)
  configure_file(${CMAKE_SOURCE_DIR}/cmake/compare_plot_script.h.in
    ${CMAKE_BINARY_DIR}/generated/app/compare_plot_script.h @ONLY)
endif()

set(RLVSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# ---- Libraries, one per layer (dependencies point downwards) ------------------
# model/   : physics, knows no integrator and no file format
# solvers/ : integrators for any f(t, y) with events, no flight physics
# io/      : config reader, tables from files, HDF5/CSV writers
# sim/     : composes models, state layout, phases and events, runs a job
file(GLOB RLVSIM_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/model/*.cpp)
add_library(rlvsim_model STATIC ${RLVSIM_MODEL_SOURCES})
target_include_directories(rlvsim_model PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rlvsim_model PUBLIC Eigen3::Eigen)
target_compile_options(rlvsim_model PRIVATE ${RLVSIM_WARNINGS})

file(GLOB RLVSIM_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solvers/*.cpp)
add_library(rlvsim_solvers STATIC ${RLVSIM_SOLVER_SOURCES})
target_include_directories(rlvsim_solvers PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rlvsim_solvers PUBLIC
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint Eigen3::Eigen fmt::fmt)
target_compile_options(rlvsim_solvers PRIVATE ${RLVSIM_WARNINGS})
# Bit for bit SUNDIALS' vector arithmetic: a * x + y must not become an FMA
# (solvers/eigen_serial_vector_ops.h).
set_source_files_properties(${CMAKE_SOURCE_DIR}/solvers/eigen_serial_vector_ops.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

file(GLOB RLVSIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/io/*.cpp)
add_library(rlvsim_io STATIC ${RLVSIM_IO_SOURCES})
target_include_directories(rlvsim_io PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS}
  ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(rlvsim_io PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(rlvsim_io PUBLIC rlvsim_model ${HDF5_LIBRARIES}
  nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(rlvsim_io PRIVATE ${RLVSIM_WARNINGS})

file(GLOB RLVSIM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/*.cpp)
add_library(rlvsim_sim STATIC ${RLVSIM_SIM_SOURCES})
add_dependencies(rlvsim_sim rlvsim_version)  # sim/job.cpp, campaign*.cpp, ascent_optimizer.cpp include it
target_include_directories(rlvsim_sim PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rlvsim_sim PUBLIC rlvsim_model rlvsim_solvers rlvsim_io NLopt::nlopt_cxx)
target_compile_options(rlvsim_sim PRIVATE ${RLVSIM_WARNINGS})
target_compile_definitions(rlvsim_sim PRIVATE
  RLVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# ---- Command-line program (thin: parses arguments, calls sim/) ----------------
file(GLOB RLVSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
if(RLVSIM_APP_SOURCES)
  add_executable(rlvsim ${RLVSIM_APP_SOURCES})
  add_dependencies(rlvsim rlvsim_version)  # app/main.cpp includes it
  target_link_libraries(rlvsim PRIVATE rlvsim_sim CLI11::CLI11)
  target_include_directories(rlvsim PRIVATE ${CMAKE_BINARY_DIR}/generated)
  target_compile_options(rlvsim PRIVATE ${RLVSIM_WARNINGS})
  if(MPI_C_FOUND)
    target_link_libraries(rlvsim PRIVATE MPI::MPI_C)
    target_compile_definitions(rlvsim PRIVATE RLVSIM_HAVE_MPI=1)
  else()
    message(STATUS "rlvsim: no MPI found (libopenmpi-dev): montecarlo runs on threads only")
  endif()
endif()

# ---- Validation programs -------------------------------------------------------
if(EXISTS ${CMAKE_SOURCE_DIR}/validation/nesc_compare.cpp)
  add_executable(nesc_compare ${CMAKE_SOURCE_DIR}/validation/nesc_compare.cpp)
  target_link_libraries(nesc_compare PRIVATE rlvsim_sim CLI11::CLI11)
endif()

# ---- Benchmarks (not part of the test suite) -----------------------------------
file(GLOB RLVSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
foreach(src ${RLVSIM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rlvsim_sim CLI11::CLI11)
  target_compile_definitions(${name} PRIVATE RLVSIM_SOURCE_DIR_BENCH="${CMAKE_SOURCE_DIR}")
endforeach()

# ---- Fuzz targets (RLVSIM_FUZZ; not part of the test suite) ----------------------
if(RLVSIM_FUZZ)
  add_executable(config_fuzzer ${CMAKE_SOURCE_DIR}/fuzz/config_fuzzer.cpp)
  target_link_libraries(config_fuzzer PRIVATE rlvsim_sim)
  target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(config_fuzzer PRIVATE RLVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# ---- Tests: one doctest executable per test file, mirrored tree -----------------
enable_testing()
add_library(rlvsim_doctest_main STATIC ${CMAKE_SOURCE_DIR}/tests/doctest_main.cpp)
target_link_libraries(rlvsim_doctest_main PUBLIC doctest::doctest)
target_include_directories(rlvsim_doctest_main PRIVATE ${CMAKE_SOURCE_DIR})
file(GLOB_RECURSE RLVSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cpp)
foreach(src ${RLVSIM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(group ${dir} NAME)
  set(target ${group}_${name})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE rlvsim_sim rlvsim_doctest_main)
  target_compile_definitions(${target} PRIVATE
    RLVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    RLVSIM_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    RLVSIM_BINARY="${CMAKE_BINARY_DIR}/rlvsim")
  add_test(NAME ${target} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  # 77: a test case skipped because ../shared is absent (tests/shared_data.h).
  set_tests_properties(${target} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
